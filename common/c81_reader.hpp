#pragma once
// Reader of C81 airfoil tables, the rotorcraft industry's exchange format for section
// coefficients versus angle of attack and Mach number.
//
// Layout (Fortran formats of the original C81 program):
//   header         A30,6I2   title, then Mach and alpha counts of the CL, CD and CM blocks
//   per block      7X,9F7.0  the block's Mach numbers, continued on lines that leave columns
//                            1-7 blank when there are more than 9
//                  10F7.0/(7X,9F7.0)  per angle of attack: alpha (deg), then one coefficient
//                            per Mach number, continued the same way
// Blocks come in the order CL, CD, CM. Lines before the header are skipped: some codes prefix the
// table with records of their own (the HART II table distributed with OpenCOPTER starts with five
// such lines).
//
// Numbers are read field by field as written, separated by blanks; numbers written without a
// blank between them (a minus sign starting the next field, "-1.161-1.161") are split at the
// sign. Tables from the wild whose spacing drifts from strict 7-column fields are thus read
// correctly. Where such splitting cannot separate two numbers (two decimal points in one word),
// the line is read in strict 7-column fields instead. A blank field is never read as zero: it is
// a missing value and an error, as are rows with more or fewer values than the header's Mach
// count, non-increasing angles or Mach numbers, truncated blocks and text after the CM block.
// Every error is an rw::InputError "file:line:column: what was expected, what was found".
#include <iosfwd>
#include <string>

#include "common/airfoil_table.hpp"

namespace rw {

// Parses C81 text; `source` names the file in error messages.
AirfoilTable parse_c81(std::istream& in, const std::string& source);

// Opens and parses a C81 file (rw::InputError if it cannot be opened).
AirfoilTable read_c81_file(const std::string& path);

}  // namespace rw
