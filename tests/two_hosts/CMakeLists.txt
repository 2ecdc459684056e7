# Two hosts: network namespaces joined by a veth pair (skipped, saying why, where they cannot
# be created). Measures timing, so it runs alone.
add_test(NAME two_hosts_netns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_hosts_test.sh)
set_tests_properties(two_hosts_netns PROPERTIES
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR};AUGTASK_SANITIZE=${AUGTASK_SANITIZE}"
  LABELS two_hosts TIMEOUT 180 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
