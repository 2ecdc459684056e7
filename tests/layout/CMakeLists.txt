# The layers of docs/design.md ("Layout"): every #include points down (include_layers), and the
# check finds each kind of violation planted in a small tree (include_layers_self_test).
add_test(NAME include_layers
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_test.py
                 --root ${CMAKE_SOURCE_DIR})
add_test(NAME include_layers_self_test
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_test.py
                 --self-test)
set_tests_properties(include_layers include_layers_self_test PROPERTIES LABELS unit TIMEOUT 60)
