# grf_idl: the DDS types of the topic table, generated from the IDL files in this folder by
# fastddsgen at build time (the output carries run-specific comments: it lives in the build
# tree only and is never committed).
#
# Consumers include the generated headers flat, e.g. #include "GrfTypesPubSubTypes.h", and must
# call the generated registerGrfTypesTypes() before creating any participant (notes/fastdds-2.9.md).

find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

# One entry per IDL file; each one yields six generated files.
set(GRF_IDL_FILES
  GrfTypes.idl)
# IDL files generated without type objects (four files each): the ROS 2 messages, whose
# participants announce no type information (Ros2Types.idl).
set(GRF_IDL_PLAIN_FILES
  Ros2Types.idl)

set(GRF_IDL_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)

set(GRF_IDL_GENERATED_SOURCES "")
set(GRF_IDL_GENERATED_HEADERS "")
foreach(idl IN LISTS GRF_IDL_FILES)
  get_filename_component(idl_name ${idl} NAME_WE)
  set(idl_path ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
  set(idl_sources
    ${GRF_IDL_OUT_DIR}/${idl_name}.cxx
    ${GRF_IDL_OUT_DIR}/${idl_name}PubSubTypes.cxx
    ${GRF_IDL_OUT_DIR}/${idl_name}TypeObject.cxx)
  set(idl_headers
    ${GRF_IDL_OUT_DIR}/${idl_name}.h
    ${GRF_IDL_OUT_DIR}/${idl_name}PubSubTypes.h
    ${GRF_IDL_OUT_DIR}/${idl_name}TypeObject.h)
  # -replace: without it fastddsgen silently keeps existing (stale) files.
  # -typeobject: needed by ContentFilteredTopic. The output directory must exist first.
  # register_once.cmake: the type objects are registered once, not in every constructor.
  add_custom_command(
    OUTPUT ${idl_sources} ${idl_headers}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${GRF_IDL_OUT_DIR}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -typeobject -d ${GRF_IDL_OUT_DIR} ${idl_path}
    COMMAND ${CMAKE_COMMAND} -DFILE=${GRF_IDL_OUT_DIR}/${idl_name}TypeObject.cxx -DNAME=${idl_name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/register_once.cmake
    COMMAND ${CMAKE_COMMAND} -DFILE=${GRF_IDL_OUT_DIR}/${idl_name}PubSubTypes.cxx
            -P ${CMAKE_CURRENT_SOURCE_DIR}/catch_cdr_errors.cmake
    DEPENDS ${idl_path} ${CMAKE_CURRENT_SOURCE_DIR}/register_once.cmake ${CMAKE_CURRENT_SOURCE_DIR}/catch_cdr_errors.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "fastddsgen ${idl}"
    VERBATIM)
  list(APPEND GRF_IDL_GENERATED_SOURCES ${idl_sources})
  list(APPEND GRF_IDL_GENERATED_HEADERS ${idl_headers})
endforeach()

foreach(idl IN LISTS GRF_IDL_PLAIN_FILES)
  get_filename_component(idl_name ${idl} NAME_WE)
  set(idl_path ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
  set(idl_sources ${GRF_IDL_OUT_DIR}/${idl_name}.cxx ${GRF_IDL_OUT_DIR}/${idl_name}PubSubTypes.cxx)
  set(idl_headers ${GRF_IDL_OUT_DIR}/${idl_name}.h ${GRF_IDL_OUT_DIR}/${idl_name}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${idl_sources} ${idl_headers}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${GRF_IDL_OUT_DIR}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -d ${GRF_IDL_OUT_DIR} ${idl_path}
    COMMAND ${CMAKE_COMMAND} -DFILE=${GRF_IDL_OUT_DIR}/${idl_name}PubSubTypes.cxx
            -P ${CMAKE_CURRENT_SOURCE_DIR}/catch_cdr_errors.cmake
    DEPENDS ${idl_path} ${CMAKE_CURRENT_SOURCE_DIR}/catch_cdr_errors.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "fastddsgen ${idl}"
    VERBATIM)
  list(APPEND GRF_IDL_GENERATED_SOURCES ${idl_sources})
  list(APPEND GRF_IDL_GENERATED_HEADERS ${idl_headers})
endforeach()

add_library(grf_idl STATIC ${GRF_IDL_GENERATED_SOURCES} ${GRF_IDL_GENERATED_HEADERS})
# The generated code is C++17: as C++20 with -Wpedantic it hits an ambiguous operator== in
# fastcdr/fastrtps headers. Its own warnings are silenced here only (not via grf_build_flags).
set_target_properties(grf_idl PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
target_compile_options(grf_idl PRIVATE -w)
target_include_directories(grf_idl PUBLIC $<BUILD_INTERFACE:${GRF_IDL_OUT_DIR}>)
target_link_libraries(grf_idl PUBLIC fastrtps fastcdr)
