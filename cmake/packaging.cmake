# Installation layout of the kiosk pieces and the Debian package (CPack DEB).
#
#   cmake -S . -B build -DCMAKE_INSTALL_PREFIX=/usr
#   cmake --build build && (cd build && cpack -G DEB)
#
# Build a package with prefix /usr: the unit's ExecStart= and the config
# path are baked in from the configured prefix.

option(FANDECK_SYSTEMD "Install the systemd unit, the sysusers.d file and the udev rule" ON)

# System directories come from the systemd and udev pkg-config files (on
# Debian 12: packages "systemd" and "udev"). They are cache variables so a
# /usr/local or staged build can point them elsewhere (by default even a
# /usr/local install puts them where systemd and udev look). The fallbacks
# are Debian 12's own values, for machines without those .pc files.
function(fandeck_system_dir var module pcvar fallback suffix doc)
  if(NOT DEFINED CACHE{${var}})
    pkg_get_variable(found ${module} ${pcvar})
    if(NOT found)
      set(found "${fallback}")
      message(STATUS "${module}.pc has no ${pcvar}; using ${found}")
    endif()
    set(${var} "${found}${suffix}" CACHE PATH "${doc}")
  endif()
endfunction()
fandeck_system_dir(FANDECK_SYSTEMD_UNIT_DIR systemd systemdsystemunitdir /lib/systemd/system ""
                   "Directory for fandeck.service")
fandeck_system_dir(FANDECK_SYSUSERS_DIR systemd sysusersdir /usr/lib/sysusers.d ""
                   "Directory for the sysusers.d file")
fandeck_system_dir(FANDECK_UDEV_RULES_DIR udev udevdir /lib/udev /rules.d
                   "Directory for 70-fandeck.rules")

set(FANDECK_CONFIG_FILE "${CMAKE_INSTALL_FULL_SYSCONFDIR}/fandeck/fandeck.toml")
target_compile_definitions(fandeck_daemon PRIVATE FANDECK_CONFIG_FILE="${FANDECK_CONFIG_FILE}")

configure_file(${PROJECT_SOURCE_DIR}/daemon/fandeck.service.in
               ${PROJECT_BINARY_DIR}/daemon/fandeck.service @ONLY)

install(FILES ${PROJECT_SOURCE_DIR}/daemon/fandeck.toml
        DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/fandeck)
if(FANDECK_SYSTEMD)
  install(FILES ${PROJECT_BINARY_DIR}/daemon/fandeck.service DESTINATION ${FANDECK_SYSTEMD_UNIT_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/daemon/fandeck.sysusers DESTINATION ${FANDECK_SYSUSERS_DIR}
          RENAME fandeck.conf)
  install(FILES ${PROJECT_SOURCE_DIR}/udev/70-fandeck.rules DESTINATION ${FANDECK_UDEV_RULES_DIR})
endif()

# ---- Debian package -------------------------------------------------------
set(FANDECK_SYSUSERS_FILE "${FANDECK_SYSUSERS_DIR}/fandeck.conf")
foreach(script postinst prerm postrm)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/${script}.in
                 ${PROJECT_BINARY_DIR}/debian/${script} @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                  WORLD_READ WORLD_EXECUTE)
endforeach()
# dpkg keeps local edits of a conffile across upgrades.
file(WRITE ${PROJECT_BINARY_DIR}/debian/conffiles "${FANDECK_CONFIG_FILE}\n")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fandeck)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "fandeck maintainers <fandeck@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_STRIP_FILES TRUE)
# Libraries from dpkg-shlibdeps; the font is loaded at run time, so name it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd, udev")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libinput-tools")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_BINARY_DIR}/debian/postinst ${PROJECT_BINARY_DIR}/debian/prerm
    ${PROJECT_BINARY_DIR}/debian/postrm ${PROJECT_BINARY_DIR}/debian/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
