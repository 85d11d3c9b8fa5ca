#include "app/json_file.hpp"

#include <fstream>

#include "core/errors.hpp"

namespace tandem::app {

void write_json_file(const nlohmann::json& json, const std::string& path) {
  std::ofstream file(path);
  if (!file) throw InputError("", "cannot write the result file " + path);
  file << json.dump(2) << "\n";
  if (!file) throw InputError("", "writing the result file " + path + " failed");
}

}  // namespace tandem::app
