# grf-security: the bash script that makes a swarm's DDS-Security credentials with openssl (the
# identity and permissions CAs, the signed governance, one folder per process). Nothing to build;
# installed next to the programs (component runtime, package grf-swarm). See README.md here.
include(GNUInstallDirs)
install(PROGRAMS grf-security DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
