# Installs the built project into WORK_DIR/prefix, configures and builds the embedding
# example as a separate CMake project against the installed package, and runs it.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(required include/huygens/huygens.hpp lib/cmake/huygens/huygensConfig.cmake bin/huygens)
  if(NOT EXISTS ${WORK_DIR}/prefix/${required})
    message(FATAL_ERROR "install is missing ${required}")
  endif()
endforeach()
# Shaders must be inside the library: nothing like a .spv may be installed.
file(GLOB_RECURSE stray_shaders ${WORK_DIR}/prefix/*.spv ${WORK_DIR}/prefix/*.comp)
if(stray_shaders)
  message(FATAL_ERROR "installed shader files (should be embedded): ${stray_shaders}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer against the installed package failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND ${WORK_DIR}/build/huygens_embed_example - 2 ${WORK_DIR}/embedded.exr
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc)
  message(FATAL_ERROR "the consumer failed to run: ${rc}")
endif()
if(NOT EXISTS ${WORK_DIR}/embedded.exr)
  message(FATAL_ERROR "the consumer wrote no EXR")
endif()
