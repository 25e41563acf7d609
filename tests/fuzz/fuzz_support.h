#pragma once
// What every fuzz target shares: a scratch folder per process with the fixed files a target
// needs beside its input, and the rule that only InputError is an acceptable answer to bad
// input (any other exception escapes, and libFuzzer reports it as a crash).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace varplan::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("varplan-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path file = scratch() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  return file;
}

inline std::string textOf(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/** The input split at the first line "----": two documents for targets that read two files. */
inline std::pair<std::string, std::string> splitTwo(const std::string& text) {
  const std::string mark = "\n----\n";
  const auto at = text.find(mark);
  if (at == std::string::npos) return {text, ""};
  return {text.substr(0, at), text.substr(at + mark.size())};
}

inline constexpr const char* kTwoLinkRobot =
    "planar_chain:\n  base: [0, 0]\n  link_lengths: [5, 5]\n  link_width: 2\n"
    "  joint_limits: [[-180, 180], [-170, 170]]\n";
inline constexpr const char* kOneBoxWorld =
    "polygons:\n  - [[4, 4], [7, 4], [7, 7], [4, 7]]\nbounds: [-12, -12, 12, 12]\n";
inline constexpr const char* kGoodProblem =
    "format_version: 1\nrobot: two_link.yaml\nworld: one_box.yaml\nstart: [-90, 0]\n"
    "goal: [-10, 20]\nplugins:\n  seed: straight_line\n  solver: none\n";
inline constexpr const char* kTwoLinkUrdf = R"(<robot name="arm">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="link1"><collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>
)";

}  // namespace varplan::fuzz
