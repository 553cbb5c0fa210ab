#include "grf/dds/content_filter.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

namespace grf::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// CDR: a 4-byte encapsulation header (its second byte is 1 for little endian: CDR_LE 0x0001,
// PL_CDR_LE 0x0003), then the members, aligned to their size relative to the data start.
constexpr std::uint32_t kHeader = 4;
constexpr std::uint32_t kKeyOffset = kHeader + 0;  // first member: uint32
constexpr std::uint32_t kXOffset = kHeader + 8;    // RobotState: id, group (uint32 each), x, y (double)
constexpr std::uint32_t kYOffset = kHeader + 16;

bool littleEndian(const fdds::IContentFilter::SerializedPayload& p) { return (p.data[1] & 0x01) != 0; }

template <class T>
T readAt(const fdds::IContentFilter::SerializedPayload& p, std::uint32_t offset) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p.data + offset, sizeof(T));
  constexpr std::uint16_t kProbe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*>(&kProbe) == 1;
  if (littleEndian(p) != host_little) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return v;
}

// Splits an expression into tokens: identifiers, %n, operators.
std::vector<std::string> tokens(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      ++i;
    } else if (c == '=' || c == '<' || c == '>') {
      out.emplace_back(1, c);
      ++i;
    } else {
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\n' && s[j] != '=' && s[j] != '<' && s[j] != '>')
        ++j;
      out.emplace_back(s.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  return s;
}

bool parseUnsigned(const char* text, std::uint32_t& out) {
  if (text == nullptr || *text == '\0') return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (errno != 0 || *end != '\0' || v > 0xFFFFFFFFull || text[0] == '-') return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

bool parseDouble(const char* text, double& out) {
  if (text == nullptr || *text == '\0') return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text, &end);
  return errno == 0 && *end == '\0' && std::isfinite(out);
}

const char* keyMember(std::string_view type) {
  if (type == "grf_msgs::Sensing" || type == "grf_msgs::VelocityCommand") return "robot_id";
  if (type == "grf_msgs::RobotState" || type == "grf_msgs::AgentStatus") return "id";
  return nullptr;
}

}  // namespace

bool GrfContentFilter::evaluate(const SerializedPayload& p, const FilterSampleInfo&, const GUID_t&) const {
  // A payload too short to hold the fields is let through: the reader's validation counts it.
  if (kind == Kind::KeyEquals) {
    if (p.length < kKeyOffset + 4) return true;
    return readAt<std::uint32_t>(p, kKeyOffset) == key;
  }
  if (p.length < kYOffset + 8) return true;
  const double x = readAt<double>(p, kXOffset), y = readAt<double>(p, kYOffset);
  return x > x0 && x < x1 && y > y0 && y < y1;
}

ReturnCode_t GrfContentFilterFactory::create_content_filter(const char*, const char* type_name,
                                                            const fdds::TopicDataType*, const char* expression,
                                                            const ParameterSeq& params,
                                                            fdds::IContentFilter*& instance) {
  GrfContentFilter parsed;
  if (instance != nullptr) parsed = *static_cast<GrfContentFilter*>(instance);
  if (expression != nullptr) {
    const std::vector<std::string> t = tokens(expression);
    const char* key = keyMember(type_name != nullptr ? type_name : "");
    if (key != nullptr && t.size() == 3 && t[0] == key && t[1] == "=" && t[2] == "%0") {
      parsed.kind = GrfContentFilter::Kind::KeyEquals;
    } else if (type_name != nullptr && std::string_view(type_name) == "grf_msgs::RobotState" && t.size() == 15 &&
               t[0] == "x" && t[1] == ">" && t[2] == "%0" && upper(t[3]) == "AND" && t[4] == "x" && t[5] == "<" &&
               t[6] == "%1" && upper(t[7]) == "AND" && t[8] == "y" && t[9] == ">" && t[10] == "%2" &&
               upper(t[11]) == "AND" && t[12] == "y" && t[13] == "<" && t[14] == "%3") {
      parsed.kind = GrfContentFilter::Kind::Box;
    } else {
      return ReturnCode_t::RETCODE_BAD_PARAMETER;
    }
  }
  if (parsed.kind == GrfContentFilter::Kind::KeyEquals) {
    if (params.length() != 1 || !parseUnsigned(params[0], parsed.key)) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  } else {
    if (params.length() != 4 || !parseDouble(params[0], parsed.x0) || !parseDouble(params[1], parsed.x1) ||
        !parseDouble(params[2], parsed.y0) || !parseDouble(params[3], parsed.y1)) {
      return ReturnCode_t::RETCODE_BAD_PARAMETER;
    }
  }
  if (instance == nullptr) instance = new GrfContentFilter();
  *static_cast<GrfContentFilter*>(instance) = parsed;
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t GrfContentFilterFactory::delete_content_filter(const char*, fdds::IContentFilter* instance) {
  delete static_cast<GrfContentFilter*>(instance);
  return ReturnCode_t::RETCODE_OK;
}

GrfContentFilterFactory& GrfContentFilterFactory::instance() {
  static GrfContentFilterFactory factory;
  return factory;
}

}  // namespace grf::dds
