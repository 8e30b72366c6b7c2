#include "export/JsonText.hpp"

#include <json-c/json.h>

namespace heatcover::out {

std::string json_text(const CPLJSONObject& value, bool pretty) {
  json_c_set_serialization_double_format("%.15g", JSON_C_OPTION_THREAD);
  const int flags = (pretty ? JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED : JSON_C_TO_STRING_PLAIN) |
                    JSON_C_TO_STRING_NOSLASHESCAPE;
  const char* text = json_object_to_json_string_ext(static_cast<json_object*>(value.GetInternalHandle()), flags);
  std::string out = text ? text : "null";
  json_c_set_serialization_double_format(nullptr, JSON_C_OPTION_THREAD);
  return out;
}

void add_json_double(CPLJSONObject& object, const char* name, double value) {
  json_object_object_add(static_cast<json_object*>(object.GetInternalHandle()), name, json_object_new_double(value));
}

}  // namespace heatcover::out
