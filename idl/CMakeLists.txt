# Message types: fastddsgen (and Cyclone's idlc) generate code into the build tree at build time.
set(MAVSTACK_IDL_FAMILIES header sensors state control trajectory status)
set(MAVSTACK_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/mavstack/msg)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen/mavstack/msg)
file(MAKE_DIRECTORY ${gen_dir})

set(idl_files)
foreach(family ${MAVSTACK_IDL_FAMILIES})
  list(APPEND idl_files ${MAVSTACK_IDL_DIR}/${family}.idl)
endforeach()

set(generated)
foreach(family ${MAVSTACK_IDL_FAMILIES})
  set(outs ${gen_dir}/${family}.h ${gen_dir}/${family}.cxx
           ${gen_dir}/${family}PubSubTypes.h ${gen_dir}/${family}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outs}
    COMMAND ${FASTDDSGEN} -replace -I ${MAVSTACK_IDL_DIR} -d ${gen_dir} ${MAVSTACK_IDL_DIR}/${family}.idl
    DEPENDS ${idl_files}
    COMMENT "fastddsgen ${family}.idl"
    VERBATIM)
  list(APPEND generated ${outs})
endforeach()
set_source_files_properties(${generated} PROPERTIES GENERATED TRUE COMPILE_OPTIONS "-w")

# The IDL text is compiled in: the recorder writes it as the MCAP schema, `mav topics` shows it.
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/gen/embedded_idl.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DIDL_DIR=${MAVSTACK_IDL_DIR}
          "-DFAMILIES=${MAVSTACK_IDL_FAMILIES}" -DTOPICS=${CMAKE_CURRENT_SOURCE_DIR}/topics.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/topics.yaml ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "embedding IDL and topics.yaml"
  VERBATIM)

add_library(mavstack_idl SHARED ${generated} ${embedded} src/type_table.cpp)
add_library(mavstack::idl ALIAS mavstack_idl)
target_include_directories(mavstack_idl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/gen>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mavstack_idl PUBLIC fastcdr fastrtps)

# Cyclone DDS C types from the same IDL: for the recorder and the interoperability tests.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND AND CYCLONE_IDLC)
  set(cgen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen_cyclone/mavstack/msg)
  file(MAKE_DIRECTORY ${cgen_dir})
  set(cgenerated)
  foreach(family ${MAVSTACK_IDL_FAMILIES})
    add_custom_command(
      OUTPUT ${cgen_dir}/${family}.c ${cgen_dir}/${family}.h
      COMMAND ${CYCLONE_IDLC} -Wno-implicit-extensibility -I ${MAVSTACK_IDL_DIR} -o ${cgen_dir}
              ${MAVSTACK_IDL_DIR}/${family}.idl
      DEPENDS ${idl_files}
      COMMENT "idlc ${family}.idl"
      VERBATIM)
    list(APPEND cgenerated ${cgen_dir}/${family}.c)
  endforeach()
  set_source_files_properties(${cgenerated} PROPERTIES GENERATED TRUE COMPILE_OPTIONS "-w")
  add_library(mavstack_idl_cyclone ${cgenerated})
  add_library(mavstack::idl_cyclone ALIAS mavstack_idl_cyclone)
  target_include_directories(mavstack_idl_cyclone PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/gen_cyclone>)
  target_link_libraries(mavstack_idl_cyclone PUBLIC CycloneDDS::ddsc)
endif()
