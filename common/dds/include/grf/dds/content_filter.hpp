#pragma once
// A content filter class for grf-swarm's two filters, evaluated straight on the serialized
// sample: a few bytes read, no allocation.
//
// Why not Fast DDS's default DDS-SQL filter: in 2.9.1 its evaluate() deserializes every sample
// into a DynamicData, and building the DynamicData throws and catches a std::invalid_argument
// per member (DynamicData::set_default_value -> stod/stoul on an empty default). Measured here:
// ~30 exceptions per evaluation, once per sample and matched reader at the writer; 18 agents
// then ran at ~20 lock-step steps/s with the world at 100 % CPU. The expressions stay DDS-SQL;
// only the evaluating class differs (registered on every participant as kFilterClass, so the
// writers evaluate the readers' filters and filtered-out samples are never sent).
//
// Expressions understood (whitespace free-form, anything else is refused at creation):
//   "<key> = %0"                                  the first member (uint32 key) equals %0
//       grf_msgs::Sensing robot_id, grf_msgs::RobotState id, grf_msgs::VelocityCommand robot_id,
//       grf_msgs::AgentStatus id
//   "x > %0 AND x < %1 AND y > %2 AND y < %3"     grf_msgs::RobotState: position inside an open box

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include <cstdint>
#include <string>

namespace grf::dds {

inline constexpr const char* kFilterClass = "GRF_FILTER";

class GrfContentFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  enum class Kind { KeyEquals, Box };
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& info, const GUID_t& reader) const override;

  Kind kind = Kind::KeyEquals;
  std::uint32_t key = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

class GrfContentFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression, const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;

  /// The process-wide instance every Participant registers.
  static GrfContentFilterFactory& instance();
};

}  // namespace grf::dds
