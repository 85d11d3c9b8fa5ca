#include "app/json_file.hpp"

namespace tandem::app {

void write_json_file(const nlohmann::json& json, const OutputFile& output) {
  output.write([&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

}  // namespace tandem::app
