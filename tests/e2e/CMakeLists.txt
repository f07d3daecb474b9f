# End-to-end tests of the link (issue 4, docs/link.md): footnav-cli
# virtual-device, record and live, and socat, through real pseudo-terminals.
# Each scenario is a bash script: run_<name>.sh CLI COMPARE DATA.
add_executable(footnav_e2e_compare compare_logs.cpp)
target_link_libraries(footnav_e2e_compare PRIVATE footnav_link footnav_warnings)

find_program(FOOTNAV_SOCAT socat)
find_program(FOOTNAV_BASH bash REQUIRED)

function(footnav_e2e name)
  add_test(NAME e2e.link.${name}
           COMMAND ${FOOTNAV_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_${name}.sh $<TARGET_FILE:footnav-cli>
                   $<TARGET_FILE:footnav_e2e_compare> ${FOOTNAV_TEST_DATA})
  # Timing-sensitive (real-time streams): never two at once on a 2-core machine.
  set_tests_properties(e2e.link.${name} PROPERTIES LABELS "e2e" TIMEOUT 60 RUN_SERIAL TRUE)
endfunction()

footnav_e2e(virtual_record)
footnav_e2e(virtual_text_log)
footnav_e2e(hangup_exit4)
footnav_e2e(unplug_reconnect)
footnav_e2e(live_1khz)
footnav_e2e(ximu3_record)
footnav_e2e(ximu3_ascii_process)
if(FOOTNAV_SOCAT)
  footnav_e2e(socat_vector)
  footnav_e2e(socat_hangup)
  footnav_e2e(permission_denied)  # skipped (77) unless root with setpriv
  set_tests_properties(e2e.link.permission_denied PROPERTIES SKIP_RETURN_CODE 77)
else()
  message(STATUS "socat not found: the socat end-to-end tests are left out")
endif()
