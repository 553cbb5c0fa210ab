#include "grf/ros_names.hpp"

#include <cctype>

namespace grf::ros {

namespace {

constexpr std::string_view kId = "{id}";

std::string trimSlashes(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && s[b] == '/') ++b;
  while (e > b && s[e - 1] == '/') --e;
  return s.substr(b, e - b);
}

}  // namespace

std::string robotNamespace(const std::string& ns_template, std::uint32_t id) {
  std::string out = ns_template;
  const std::string value = std::to_string(id);
  for (auto at = out.find(kId); at != std::string::npos; at = out.find(kId, at + value.size())) {
    out.replace(at, kId.size(), value);
  }
  return out;
}

std::string ddsTopic(const std::string& ros_namespace, const std::string& topic) {
  const std::string ns = trimSlashes(ros_namespace);
  const std::string t = trimSlashes(topic);
  std::string out = kTopicPrefix;
  out += '/';
  if (!ns.empty()) out += ns + '/';
  return out + t;
}

std::string poseTopic(const RobotParams& r, std::uint32_t id) {
  return ddsTopic(robotNamespace(r.ros_namespace, id), r.pose_topic);
}

std::string cmdTopic(const RobotParams& r, std::uint32_t id) {
  return ddsTopic(robotNamespace(r.ros_namespace, id), r.cmd_topic);
}

std::string invalidRosName(const std::string& name, bool allow_id) {
  // {id} checked as the digit it becomes (appended, not replaced in place: GCC 12 warns on that).
  const std::string trimmed = trimSlashes(name);
  std::string s;
  for (std::size_t i = 0; i < trimmed.size(); ++i) {
    if (allow_id && trimmed.compare(i, kId.size(), kId) == 0) {
      s += '0';
      i += kId.size() - 1;
    } else {
      s += trimmed[i];
    }
  }
  if (s.find("//") != std::string::npos) return "has an empty token ('//')";
  if (s.find("__") != std::string::npos) return "has '__' (not allowed in ROS 2 names)";
  bool token_start = true;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '/') {
      token_start = true;
      continue;
    }
    if (!std::isalnum(c) && ch != '_') {
      return std::string("has '") + ch + "' (ROS 2 names take letters, digits, '_' and '/'" +
             (allow_id ? ", and {id}" : "") + ")";
    }
    if (token_start && std::isdigit(c)) return "has a token starting with a digit";
    token_start = false;
  }
  return "";
}

}  // namespace grf::ros
