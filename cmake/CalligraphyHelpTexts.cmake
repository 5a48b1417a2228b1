# SPDX-License-Identifier: Apache-2.0
# Included by the scripts that turn calligraphy-studio's own help texts into documentation
# (GenerateManPage.cmake: the man page; GenerateDocs.cmake: docs/cli.md), so that both find the
# same commands the same way. Needs STUDIO, the calligraphy-studio binary.
#
# calligraphy_batch_commands() sets, in the caller's scope:
#   help_top        `calligraphy-studio --help`
#   help_overview   `calligraphy-studio --batch --help` (the command list)
#   commands        every command, its words joined by "_" (dataset_info, train-evaluator, …)
#   help_<command>  `calligraphy-studio --batch <command words> --help`
# and fails when a help text cannot be had.

# Help text → lines, kept safe from CMake's list syntax (";" and unbalanced brackets).
function(_help_lines text out)
  string(REPLACE ";" "@SEMICOLON@" text "${text}")
  string(REPLACE "[" "@LBRACKET@" text "${text}")
  string(REPLACE "]" "@RBRACKET@" text "${text}")
  string(REGEX REPLACE "\n$" "" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

# A line of _help_lines with its placeholders back.
function(_help_line_text line out)
  string(REPLACE "@SEMICOLON@" ";" line "${line}")
  string(REPLACE "@LBRACKET@" "[" line "${line}")
  string(REPLACE "@RBRACKET@" "]" line "${line}")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

function(_help out)
  execute_process(COMMAND "${STUDIO}" ${ARGN} OUTPUT_VARIABLE text RESULT_VARIABLE status
                  ERROR_VARIABLE ignored)
  set(${out} "${text}" PARENT_SCOPE)
  set(${out}_STATUS "${status}" PARENT_SCOPE)
endfunction()

macro(calligraphy_batch_commands)
  _help(help_top --help)
  _help(help_overview --batch --help)
  if(NOT help_top_STATUS EQUAL 0 OR NOT help_overview_STATUS EQUAL 0)
    message(FATAL_ERROR "${STUDIO} --help / --batch --help failed")
  endif()

  # The commands: each overview line under "Commands:" starts with the command's one or two
  # words; a two-word command is recognised by its own help's Usage line.
  _help_lines("${help_overview}" _overview_lines)
  set(commands "")
  set(_in_commands FALSE)
  foreach(_line IN LISTS _overview_lines)
    if(_line STREQUAL "Commands:")
      set(_in_commands TRUE)
    elseif(_in_commands AND _line STREQUAL "")
      break()
    elseif(_in_commands)
      if(NOT _line MATCHES "^  ([^ ]+)( ([^ ]+))?")
        message(FATAL_ERROR "unexpected line in `--batch --help`: ${_line}")
      endif()
      set(_first "${CMAKE_MATCH_1}")
      set(_second "${CMAKE_MATCH_3}")
      _help(_text --batch ${_first} ${_second} --help)
      if(NOT _second STREQUAL "" AND _text_STATUS EQUAL 0
         AND _text MATCHES "^Usage: calligraphy-studio --batch ${_first} ${_second}( |\n)")
        set(_words "${_first} ${_second}")
      else()
        _help(_text --batch ${_first} --help)
        set(_words "${_first}")
      endif()
      if(NOT _text_STATUS EQUAL 0 OR NOT _text MATCHES "^Usage: calligraphy-studio --batch ${_words}")
        message(FATAL_ERROR "`${STUDIO} --batch ${_words} --help` gave no usage (status ${_text_STATUS})")
      endif()
      string(REPLACE " " "_" _key "${_words}")
      list(APPEND commands "${_key}")
      set(help_${_key} "${_text}")
    endif()
  endforeach()
  list(LENGTH commands _count)
  if(_count EQUAL 0)
    message(FATAL_ERROR "no commands found in `${STUDIO} --batch --help`")
  endif()
endmacro()
