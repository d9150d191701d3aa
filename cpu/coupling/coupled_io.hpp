#pragma once
// Small pieces of the coupled driver's input and output: the rows a restarted run carries over
// from the time histories written before its checkpoint, and the acoustic source history in a
// checkpoint.
#include <filesystem>
#include <vector>

#include "cpu/acoustics/surface_source.hpp"
#include "cpu/coupling/checkpoint.hpp"

namespace rw::coupling {

// Values of the rows of a CSV file (header skipped) whose first column (time, s) lies before
// `before_s`, row after row; empty when the file does not exist. The writer prints round-trip
// doubles, so the carried rows are the original values exactly.
std::vector<double> earlier_rows(const std::filesystem::path& csv, std::size_t columns,
                                 double before_s);

void put_sources(Checkpoint& cp, const acoustics::SurfaceSourceHistory& h);
// Empty history when the checkpoint holds none.
acoustics::SurfaceSourceHistory get_sources(const Checkpoint& cp);

}  // namespace rw::coupling
