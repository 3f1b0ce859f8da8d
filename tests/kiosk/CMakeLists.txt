# Kiosk pieces: configuration, control socket, sd_notify, signals, the udev
# rule (lint), and as CTest scripts the unit file, install tree and package
# scripts. A script exits 77 when its tool is missing; CTest shows that as
# "Skipped" (SKIP_RETURN_CODE), never as a pass.
fandeck_add_test(test_kiosk
  SOURCES config_test.cpp config_tables_test.cpp control_test.cpp control_parse_test.cpp notify_test.cpp udev_rule_test.cpp metrics_test.cpp
  LIBS fandeck_daemon)
target_compile_definitions(test_kiosk PRIVATE FANDECK_TEST_VERSION="${PROJECT_VERSION}")

find_program(FANDECK_SYSTEMD_ANALYZE systemd-analyze)
set(unit ${PROJECT_BINARY_DIR}/daemon/fandeck.service)
foreach(mode verify security tuio)
  add_test(NAME "kiosk: systemd-analyze ${mode}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit_check.sh ${mode}
                   "${FANDECK_SYSTEMD_ANALYZE}" ${unit} $<TARGET_FILE:fandeck>
                   ${CMAKE_CURRENT_BINARY_DIR}/unit-${mode})
  set_tests_properties("kiosk: systemd-analyze ${mode}" PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

if(FANDECK_SYSTEMD)  # the expected list names the unit, rule and sysusers file
add_test(NAME "kiosk: install into DESTDIR"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/stage ${CMAKE_INSTALL_FULL_BINDIR}
                 ${FANDECK_SYSTEMD_UNIT_DIR} ${FANDECK_SYSUSERS_DIR} ${FANDECK_UDEV_RULES_DIR}
                 ${CMAKE_INSTALL_FULL_SYSCONFDIR} ${CMAKE_INSTALL_PREFIX})
add_test(NAME "kiosk: debian package"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package_check.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/package ${CMAKE_INSTALL_FULL_BINDIR}
                 ${FANDECK_SYSTEMD_UNIT_DIR} ${FANDECK_SYSUSERS_DIR} ${FANDECK_UDEV_RULES_DIR}
                 ${FANDECK_CONFIG_FILE})
set_tests_properties("kiosk: debian package" PROPERTIES SKIP_RETURN_CODE 77)
endif()
add_test(NAME "kiosk: maintainer scripts"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/maintainer_scripts_check.sh
                 ${PROJECT_BINARY_DIR}/debian ${CMAKE_CURRENT_BINARY_DIR}/maintainer)
