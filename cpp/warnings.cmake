# One place for the flags every target of ours gets.
add_library(dancevo_warnings INTERFACE)
target_compile_options(dancevo_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
  $<$<BOOL:${DANCEVO_WERROR}>:-Werror>)

if(DANCEVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
