# Writes a C++ source whose function returns the text of a file, as a raw string
# literal, so that the library carries the file and needs no path at run time.
# Run at build time: cmake -DINPUT=... -DOUTPUT=... -DFUNCTION=... -DHEADER=... -P embed_text.cmake
foreach(variable INPUT OUTPUT FUNCTION HEADER)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "embed_text.cmake needs -D${variable}=...")
  endif()
endforeach()

file(READ "${INPUT}" text)
set(delimiter "dancevo_embedded")
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains )${delimiter}\", which would end the raw string early")
endif()

get_filename_component(input_name "${INPUT}" NAME)
set(source "// Generated at build time by cpp/motion/embed_text.cmake from ${input_name}: do not edit.
#include \"${HEADER}\"

namespace dancevo::motion {

std::string_view ${FUNCTION}() noexcept {
  static constexpr char text[] = R\"${delimiter}(${text})${delimiter}\";
  return {text, sizeof(text) - 1};
}

}  // namespace dancevo::motion
")

file(WRITE "${OUTPUT}" "${source}")
