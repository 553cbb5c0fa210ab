# Run after fastddsgen (idl/CMakeLists.txt): makes the generated <Name>PubSubType::serialize and
# ::deserialize catch every Fast CDR exception, not only NotEnoughMemoryException. fastddsgen
# 2.3.0's code lets BadParamException escape deserialize (a payload whose first encapsulation
# byte is not 0 or whose kind is unknown, a boolean byte other than 0 or 1), and Fast DDS 2.9.1's
# DataReader::take does not catch it (2.9.2 does, "Capture all fastcdr exceptions", #3541): one
# such sample from the network ended the receiving process. With this, deserialize returns false
# and Fast DDS drops the sample. Found by fuzz/fuzz_cdr (fuzz/README.md, F1).
# Arguments: -DFILE=<Name>PubSubTypes.cxx.
file(READ "${FILE}" text)
set(narrow "catch (eprosima::fastcdr::exception::NotEnoughMemoryException& /*exception*/)")
string(FIND "${text}" "${narrow}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${FILE}: no '${narrow}' to widen (fastddsgen output changed?)")
endif()
string(REPLACE "${narrow}" "catch (eprosima::fastcdr::exception::Exception& /*exception: any CDR error drops the sample*/)" text "${text}")
file(WRITE "${FILE}" "${text}")
