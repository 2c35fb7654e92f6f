# Warnings for sptune's own targets only (third-party headers are SYSTEM).
function(sptune_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           # designated initialisers of FieldDoc omit fields on purpose
                                           -Wno-missing-field-initializers)
endfunction()
