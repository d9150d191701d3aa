#pragma once
// Reads and validates a case file (YAML, SI units, angles in degrees) into an rw::Case.
#include <memory>
#include <string>
#include <vector>

#include "case_model.hpp"
#include "yaml_reader.hpp"

namespace rw {

struct LoadedCase {
  Case data;
  std::shared_ptr<input::Document> document;  // holds the resolved tree for case.resolved.yaml
  std::string resolved_yaml() const;
};

// overrides: "key.path=value" assignments applied before validation (design sweeps).
// Throws InputError naming file, line, column and key for anything malformed or non-physical.
// One microphone group (kind point, line, grid or sphere), as in a case's acoustics.observers;
// also read by noise jobs, so every input file describes microphones the same way.
ObserverGroup read_observer_group(input::MapReader& group);

LoadedCase read_case(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace rw
