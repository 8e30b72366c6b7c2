#pragma once
// JSON text from a CPLJSONObject the way our files want it: numbers with 15 significant
// digits (exact for every value we hold, without json-c's 17-digit noise such as
// 8.5455939999999995) and "/" not escaped (paths stay readable).
#include <cpl_json.h>

#include <string>

namespace heatcover::out {

std::string json_text(const CPLJSONObject& value, bool pretty = true);

// Appends a double member through json-c so that it follows the same number format
// (CPLJSONObject::Add(name, double) formats object members with its own 17 digits).
void add_json_double(CPLJSONObject& object, const char* name, double value);

}  // namespace heatcover::out
