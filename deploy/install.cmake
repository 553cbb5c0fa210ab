# Install rules and the Debian package (cmake --install, cpack -G DEB), GNUInstallDirs places:
#   bin/                                   grf-world grf-agent grf-monitor grf-launch grf-sim grf-experiment
#   share/grf-swarm/fastdds/               the Fast DDS profiles (found there by the installed programs,
#                                          grf/install_paths.hpp)
#   share/grf-swarm/scenarios/             the scenario files
#   share/grf-swarm/systemd/               the units' example environment files
#   lib/systemd/system/                    the units, their paths rewritten for the install prefix
#   share/doc/grf-swarm/                   README.md, LICENSE, deployment.md (deploy/README.md)
# and, component dev (package grf-swarm-dev), the libraries for a downstream CMake project:
#   include/grf/, include/grf/dds/         the headers of grf::core and grf::dds
#   include/grf/idl/                       the fastddsgen headers of grf::idl (included flat: "GrfTypes.h")
#   lib/                                   libgrf_core.a libgrf_dds.a libgrf_idl.a
#   lib/cmake/grf-swarm/                   grf-swarmConfig.cmake: find_package(grf-swarm CONFIG)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS grf-world grf-agent grf-monitor grf-launch grf-sim grf-experiment grf-robot-emu grf-view
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/fastdds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/grf-swarm/fastdds
        COMPONENT runtime FILES_MATCHING PATTERN "*.xml" PATTERN "README.md" PATTERN "certs" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/grf-swarm/scenarios
        COMPONENT runtime FILES_MATCHING PATTERN "*.yaml")
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/grf-swarm COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/grf-swarm
        RENAME deployment.md COMPONENT runtime)

# The units name /usr/local (a plain `cmake --install`); rewritten at install time for the prefix
# actually used (cpack installs under /usr), so that ExecStart= names the installed binaries.
file(GLOB GRF_UNITS ${PROJECT_SOURCE_DIR}/deploy/systemd/*.service)
file(GLOB GRF_UNIT_ENVS ${PROJECT_SOURCE_DIR}/deploy/systemd/*.env.example)
install(CODE "
  set(units \"${GRF_UNITS}\")
  set(envs \"${GRF_UNIT_ENVS}\")
  set(prefix \"\${CMAKE_INSTALL_PREFIX}\")
  foreach(f IN LISTS units envs)
    file(READ \"\${f}\" text)
    string(REPLACE \"/usr/local/bin\" \"\${prefix}/${CMAKE_INSTALL_BINDIR}\" text \"\${text}\")
    string(REPLACE \"/usr/local/share\" \"\${prefix}/${CMAKE_INSTALL_DATADIR}\" text \"\${text}\")
    get_filename_component(name \"\${f}\" NAME)
    if(name MATCHES \"[.]service$\")
      set(dest \"\${prefix}/lib/systemd/system\")
    else()
      set(dest \"\${prefix}/${CMAKE_INSTALL_DATADIR}/grf-swarm/systemd\")
    endif()
    file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${dest}\")
    file(WRITE \"\$ENV{DESTDIR}\${dest}/\${name}\" \"\${text}\")
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${dest}/\${name}\")
    message(STATUS \"Installing (paths for \${prefix}): \$ENV{DESTDIR}\${dest}/\${name}\")
  endforeach()
" COMPONENT runtime)

# The libraries, exported as grf::core (no DDS), grf::idl (the generated DDS types) and grf::dds
# (the DDS layer), static as in the build. Their headers come from the source tree (and the build
# tree for the generated ones); tests/install/find_package_test.sh builds a project against them.
set_target_properties(grf_core PROPERTIES EXPORT_NAME core)
set_target_properties(grf_idl PROPERTIES EXPORT_NAME idl)
set_target_properties(grf_dds PROPERTIES EXPORT_NAME dds)
# The processes' DDS-free cores (grf::world_core, grf::agent_core, grf::monitor_core): what a
# bridge to other middleware or a robot's own loop builds on.
set_target_properties(grf_world_core PROPERTIES EXPORT_NAME world_core)
set_target_properties(grf_agent_core PROPERTIES EXPORT_NAME agent_core)
set_target_properties(grf_monitor_core PROPERTIES EXPORT_NAME monitor_core)
install(TARGETS grf_core grf_dds grf_world_core grf_agent_core grf_monitor_core EXPORT grf-swarm-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS grf_idl EXPORT grf-swarm-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grf/idl)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/core/include/ ${PROJECT_SOURCE_DIR}/common/dds/include/
                  ${PROJECT_SOURCE_DIR}/world/core/include/ ${PROJECT_SOURCE_DIR}/agent/core/include/
                  ${PROJECT_SOURCE_DIR}/monitor/core/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/generated/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grf/idl
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
set(GRF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/grf-swarm)
install(EXPORT grf-swarm-targets NAMESPACE grf:: DESTINATION ${GRF_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/deploy/grf-swarmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/grf-swarmConfig.cmake INSTALL_DESTINATION ${GRF_CMAKE_DIR})
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/grf-swarmConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/grf-swarmConfig.cmake ${PROJECT_BINARY_DIR}/grf-swarmConfigVersion.cmake
        DESTINATION ${GRF_CMAKE_DIR} COMPONENT dev)

# cpack -G DEB: two packages, one per component. grf-swarm (runtime: the programs and their data,
# library dependencies found by dpkg-shlibdeps) and grf-swarm-dev (dev: static libraries, headers,
# CMake package; the -dev packages its exported targets name).
set(CPACK_PACKAGE_NAME grf-swarm)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "grf-swarm")
set(CPACK_PACKAGE_CONTACT "grf-swarm developers <grf-swarm@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Flocking-segregative robot swarms with Gibbs Random Fields over Fast DDS")
set(CPACK_PACKAGE_DESCRIPTION "A distributed runtime (world, one agent per robot, monitor over Fast DDS) and an
 in-process simulator for the GRF method of Rezeck, Assuncao and Chaimowicz (ICRA 2021).")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME grf-swarm)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
# grf-launch starts /usr/bin/fast-discovery-server for run.transport discovery.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "fastdds-tools")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME grf-swarm-dev)
set(CPACK_COMPONENT_DEV_DESCRIPTION "The static libraries grf::core, grf::idl and grf::dds, their headers and a
 CMake package: find_package(grf-swarm CONFIG).")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# What grf-swarmConfig.cmake finds (deploy/grf-swarmConfig.cmake.in).
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), libyaml-cpp-dev, nlohmann-json3-dev, libspdlog-dev, \
libfmt-dev, libfastrtps-dev, libfastcdr-dev")
include(CPack)
