# grf_core: the model, sampler, sensing emulation, kinematics, metrics, scenarios, outputs.
# No DDS in it: the agent core runs unchanged in grf-sim, grf-agent and on a robot.
file(GLOB GRF_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.cpp)
add_library(grf_core STATIC ${GRF_CORE_SOURCES})
# BUILD_INTERFACE: installed, grf::core's headers are under include/ (deploy/install.cmake).
# cxx_std_20: the headers need it (std::bit_cast, atomic notify), also in a downstream project.
target_include_directories(grf_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_compile_features(grf_core PUBLIC cxx_std_20)
target_link_libraries(grf_core
  PUBLIC Threads::Threads
  PRIVATE $<BUILD_INTERFACE:grf_build_flags> yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
# The version and where an installed tree keeps its data (install_paths.cpp).
include(GNUInstallDirs)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/core/src/install_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRF_VERSION="${PROJECT_VERSION}"
  GRF_SOURCE_PROFILES_DIR="${PROJECT_SOURCE_DIR}/deploy/fastdds"
  GRF_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  GRF_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")

add_subdirectory(app)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
