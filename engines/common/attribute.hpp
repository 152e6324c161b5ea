// A value that can be stored as an HDF5 attribute: the common currency of CLI parameters,
// provenance and run statistics.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace granular {
using AttrValue = std::variant<double, std::int64_t, std::string, std::vector<double>>;
using Attributes = std::vector<std::pair<std::string, AttrValue>>;
}  // namespace granular
