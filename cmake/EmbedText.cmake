# Helpers of the build-time scripts (cmake -P) that turn text files of the repository into
# generated C++ sources: db/embed_seeds.cmake (the seed files) and
# core/notation/embed_letters.cmake (the manual alphabet of the built-in ASL table).

# Writes `content` to `file` only when it differs from what is there, so that regenerating
# an unchanged source does not rebuild what includes it.
function(embed_text_write file content)
  if(EXISTS "${file}")
    file(READ "${file}" old)
    if(old STREQUAL content)
      return()
    endif()
  endif()
  file(WRITE "${file}" "${content}")
endfunction()

# Sets `out` to the bytes of the file `path` as a C++ initializer list of char literals,
# 16 to a line, and `size` to their count. Bytes rather than a raw string literal, so that no
# text can end the literal early.
function(embed_text_bytes path out size)
  file(READ "${path}" hex HEX)
  string(LENGTH "${hex}" hexLength)
  math(EXPR count "${hexLength} / 2")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
  string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){16})" "\\1\n    " bytes "${bytes}")
  set(${out} "${bytes}" PARENT_SCOPE)
  set(${size} "${count}" PARENT_SCOPE)
endfunction()
