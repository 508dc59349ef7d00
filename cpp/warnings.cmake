# One place for the flags every target of ours gets.
add_library(dancevo_warnings INTERFACE)
target_compile_options(dancevo_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
  $<$<BOOL:${DANCEVO_WERROR}>:-Werror>
  # The same numbers on every machine: no multiply-add fused into one rounding where the source
  # has two. The motion's loop is built for several processors (perform.cpp) and the loader picks
  # one; with fused multiply-adds in the AVX2 and AVX-512 builds a dance, and every grounding and
  # bake made from it, differed in the last bits from one processor to the next (a farm node, CI
  # and the animator's machine baked different keys from the same files).
  -ffp-contract=off)

if(DANCEVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
