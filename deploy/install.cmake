# Install rules and the Debian package (cmake --install, cpack -G DEB), GNUInstallDirs places:
#   bin/                                   grf-world grf-agent grf-monitor grf-launch grf-sim grf-experiment
#   share/grf-swarm/fastdds/               the Fast DDS profiles (found there by the installed programs,
#                                          grf/install_paths.hpp)
#   share/grf-swarm/scenarios/             the scenario files
#   share/grf-swarm/systemd/               the units' example environment files
#   lib/systemd/system/                    the units, their paths rewritten for the install prefix
#   share/doc/grf-swarm/                   README.md, LICENSE, deployment.md (deploy/README.md)
include(GNUInstallDirs)

install(TARGETS grf-world grf-agent grf-monitor grf-launch grf-sim grf-experiment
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

# cpack -G DEB: one package, its library dependencies found by dpkg-shlibdeps.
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
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# grf-launch starts /usr/bin/fast-discovery-server for run.transport discovery.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "fastdds-tools")
include(CPack)
