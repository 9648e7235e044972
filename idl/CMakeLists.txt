# The DDS topic types: fastddsgen runs at build time into the build tree; the generated
# code is never committed.
set(SKYROUTE_IDL_FILES skyroute_step skyroute_run)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(generated_sources "")
foreach(name ${SKYROUTE_IDL_FILES})
  set(outputs
    ${generated_dir}/idl/${name}.cxx ${generated_dir}/idl/${name}.h
    ${generated_dir}/idl/${name}PubSubTypes.cxx ${generated_dir}/idl/${name}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}/idl
    COMMAND ${FASTDDSGEN} -replace -d ${generated_dir}/idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND generated_sources ${generated_dir}/idl/${name}.cxx ${generated_dir}/idl/${name}PubSubTypes.cxx)
endforeach()

add_library(skyroute_idl ${generated_sources})
# Generated code is not ours to keep warning-free.
target_compile_options(skyroute_idl PRIVATE -w)
target_include_directories(skyroute_idl SYSTEM PUBLIC ${generated_dir})
target_link_libraries(skyroute_idl PUBLIC fastrtps fastcdr)
