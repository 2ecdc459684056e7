# Message types: C++ headers generated with LCM 1.5.3's lcm-gen at build time, and a Java jar
# (for lcm-spy) built against the same LCM's lcm.jar when javac is there.
set(LCM_GEN $<TARGET_FILE:lcm-gen>)
file(GLOB AUGTASK_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(headers)
foreach(f ${AUGTASK_LCM_FILES})
  get_filename_component(base ${f} NAME_WE)
  list(APPEND headers ${gen_dir}/augtask_msgs/${base}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${headers}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${gen_dir} ${AUGTASK_LCM_FILES}
  DEPENDS ${AUGTASK_LCM_FILES} ${LCM_GEN}
  COMMENT "lcm-gen: C++ message headers")
add_custom_target(augtask_lcmtypes_gen DEPENDS ${headers})
add_library(augtask_lcmtypes INTERFACE)
add_dependencies(augtask_lcmtypes augtask_lcmtypes_gen)
target_include_directories(augtask_lcmtypes SYSTEM INTERFACE ${gen_dir})
target_link_libraries(augtask_lcmtypes INTERFACE lcm)

# Python message types (package augtask_msgs in <build>/python, beside the augtask module): with
# PYTHONPATH=<build>/python:<build>/lcm a script encodes and decodes the project's messages with
# LCM 1.5.3's own Python module (examples/python, tests/python/lcm_types_test.py).
set(py_dir ${CMAKE_BINARY_DIR}/python)
set(py_files ${py_dir}/augtask_msgs/__init__.py)
foreach(f ${AUGTASK_LCM_FILES})
  get_filename_component(base ${f} NAME_WE)
  list(APPEND py_files ${py_dir}/augtask_msgs/${base}.py)
endforeach()
add_custom_command(
  OUTPUT ${py_files}
  COMMAND ${LCM_GEN} --python --ppath ${py_dir} ${AUGTASK_LCM_FILES}
  DEPENDS ${AUGTASK_LCM_FILES} ${LCM_GEN}
  COMMENT "lcm-gen: Python message types")
add_custom_target(augtask_lcmtypes_python ALL DEPENDS ${py_files})

find_program(JAVAC javac)
find_program(JAR jar)
get_target_property(LCM_JAR lcm-java JAR_FILE)
if(JAVAC AND JAR AND EXISTS ${LCM_JAR})
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  add_custom_command(
    OUTPUT ${CMAKE_BINARY_DIR}/augtask_msgs.jar
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/classes
    COMMAND ${LCM_GEN} --java --jpath ${java_dir}/src ${AUGTASK_LCM_FILES}
    COMMAND ${JAVAC} -nowarn -cp ${LCM_JAR} -d ${java_dir}/classes ${java_dir}/src/augtask_msgs/*.java
    COMMAND ${JAR} cf ${CMAKE_BINARY_DIR}/augtask_msgs.jar -C ${java_dir}/classes .
    DEPENDS ${AUGTASK_LCM_FILES} ${LCM_GEN}
    COMMENT "lcm-gen: Java message jar for lcm-spy")
  add_custom_target(augtask_lcmtypes_java ALL DEPENDS ${CMAKE_BINARY_DIR}/augtask_msgs.jar)
else()
  message(STATUS "javac or ${LCM_JAR} missing: no Java messages (lcm-spy cannot decode them)")
endif()

# Drake's iiwa driver messages (lcmtypes/drake/README.md: copied from Drake, BSD-3): C++ headers
# <drake/lcmt_iiwa_*.hpp> for the controller's drake_iiwa adapter and augtask-log2csv. (Python
# scripts use pydrake's own module `drake`, tests/drivers/.)
file(GLOB AUGTASK_IIWA_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/drake/*.lcm)
set(iiwa_dir ${CMAKE_CURRENT_BINARY_DIR}/iiwa_cpp)
set(iiwa_headers)
foreach(f ${AUGTASK_IIWA_LCM_FILES})
  get_filename_component(base ${f} NAME_WE)
  list(APPEND iiwa_headers ${iiwa_dir}/drake/${base}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${iiwa_headers}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${iiwa_dir} ${AUGTASK_IIWA_LCM_FILES}
  DEPENDS ${AUGTASK_IIWA_LCM_FILES} ${LCM_GEN}
  COMMENT "lcm-gen: Drake's iiwa messages")
add_custom_target(augtask_iiwa_lcmtypes_gen DEPENDS ${iiwa_headers})
add_library(augtask_iiwa_lcmtypes INTERFACE)
add_dependencies(augtask_iiwa_lcmtypes augtask_iiwa_lcmtypes_gen)
target_include_directories(augtask_iiwa_lcmtypes SYSTEM INTERFACE ${iiwa_dir})
target_link_libraries(augtask_iiwa_lcmtypes INTERFACE lcm)
