# Each idl/NAME.idl becomes a library Sot::idl_NAME with the C++ stubs and skeletons that
# omniidl generates into the build tree (#include "NAME.hh").
pkg_check_modules(OMNIORB REQUIRED IMPORTED_TARGET omniORB4 omnithread4 omniCOS4)
find_program(OMNIIDL omniidl REQUIRED)

file(GLOB _sot_idl_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${_gen})
foreach(_idl IN LISTS _sot_idl_files)
  get_filename_component(_name ${_idl} NAME_WE)
  add_custom_command(
    OUTPUT ${_gen}/${_name}.hh ${_gen}/${_name}SK.cc
    COMMAND ${OMNIIDL} -bcxx -Wbh=.hh -Wbs=SK.cc -C${_gen} -I${CMAKE_CURRENT_SOURCE_DIR} ${_idl}
    DEPENDS ${_idl} ${_sot_idl_files}
    COMMENT "omniidl ${_name}.idl")
  add_library(idl_${_name} STATIC ${_gen}/${_name}SK.cc)
  add_library(Sot::idl_${_name} ALIAS idl_${_name})
  target_include_directories(idl_${_name} SYSTEM PUBLIC ${_gen})
  target_link_libraries(idl_${_name} PUBLIC PkgConfig::OMNIORB)
endforeach()
