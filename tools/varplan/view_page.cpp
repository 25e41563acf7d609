// The viewer page: the template and bundle installed with the core library, the data inlined.
#include <filesystem>
#include <stdexcept>

#include "varplan/kit/loading/input_file.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_registry.h"
#include "varplan/view_data.h"

namespace varplan::cli {
namespace fs = std::filesystem;
namespace {

/** share/varplan/viewer beside the core library's folder, in the build tree and the prefix. */
fs::path viewerDirectory() {
  const fs::path core = PluginRegistry::coreLibraryDirectory();
  if (core.empty())
    throw std::runtime_error("cannot locate the core library, beside which the viewer is installed");
  return (core / VARPLAN_VIEWER_FROM_LIBDIR).lexically_normal();
}

std::string viewerFile(const char* name) {
  const fs::path file = viewerDirectory() / name;
  std::error_code error;
  if (!fs::exists(file, error)) {
    throw std::runtime_error("the viewer is not built: " + file.string() +
                             " is missing (the build needs npm; see docs/viewer.md)");
  }
  return detail::readInputText(file);
}

void replaceOnce(std::string& text, const std::string& marker, const std::string& value) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::runtime_error("the viewer's page template lacks " + marker);
  text.replace(at, marker.size(), value);
}

/** Text safe inside a <script> element: no "</" that could close it. */
std::string scriptSafe(std::string text) {
  for (auto at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

std::string htmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string viewPage(const nlohmann::json& data, const std::string& title) {
  std::string page = viewerFile("page.html");
  const std::string script = viewerFile("viewer.js");
  if (script.find("</script") != std::string::npos)
    throw std::runtime_error("the viewer's bundle contains </script and cannot be inlined");
  // The data last: it is the largest and may contain anything, markers included.
  replaceOnce(page, "@TITLE@", htmlEscaped(title));
  replaceOnce(
      page, "@LEGEND@",
      "path: clearance colour (red contact, green at the target); seed: grey dashes; start and goal: blue");
  replaceOnce(page, "@SCRIPT@", script);
  replaceOnce(page, "@DATA@", scriptSafe(data.dump()));
  return page;
}

}  // namespace varplan::cli
