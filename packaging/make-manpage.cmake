# Writes skinscreen(1) from the command line's own --help texts, so the manual page says exactly
# what the program says (run at build time: cmake -DCLI=path/to/skinscreen -DOUT=skinscreen.1
# -DVERSION=x.y.z -P make-manpage.cmake). Each command's help goes in as a preformatted block.
execute_process(COMMAND "${CLI}" --help OUTPUT_VARIABLE usage RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "'${CLI} --help' failed (${rc})")
endif()

# roff needs backslashes doubled and a leading '.' or "'" escaped.
function(roff_escape in outvar)
    string(REPLACE "\\" "\\e" t "${in}")
    string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" t "${t}")
    string(REPLACE "-" "\\-" t "${t}")
    set(${outvar} "${t}" PARENT_SCOPE)
endfunction()

string(REGEX MATCH "Commands:\n(.*)\n\nRun" _ "${usage}")
set(listing "${CMAKE_MATCH_1}")
string(REPLACE "\n" ";" lines "${listing}")
set(commands "")
foreach(l IN LISTS lines)
    if(l MATCHES "^  ([a-z-]+) ")
        list(APPEND commands "${CMAKE_MATCH_1}")
    endif()
endforeach()
if(NOT commands)
    message(FATAL_ERROR "no commands in '${CLI} --help'")
endif()

string(TIMESTAMP year "%Y" UTC)
roff_escape("${usage}" usage_roff)
set(page ".\\\" -*- coding: utf-8 -*-
.TH SKINSCREEN 1 \"${year}\" \"skinscreen ${VERSION}\" \"User Commands\"
.SH NAME
skinscreen \\- Skin-Screen Studio's command line: predict, adapt and tattoo colour designs on skin
.SH SYNOPSIS
.B skinscreen
\\fICOMMAND\\fR [\\fIoptions\\fR]
.br
.B skinscreen
\\fICOMMAND\\fR \\-\\-help
.SH DESCRIPTION
Everything the studio (skinscreen\\-studio) computes, headless. Numbers in the files it writes
never follow the desktop's locale.
.PP
.nf
${usage_roff}
.fi
.SH COMMANDS
")
foreach(c IN LISTS commands)
    execute_process(COMMAND "${CLI}" ${c} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "'${CLI} ${c} --help' failed (${rc})")
    endif()
    # QCommandLineParser names the binary by its path: the page names the command.
    string(REGEX REPLACE "Usage: [^ \n]*skinscreen" "Usage: skinscreen ${c}" help "${help}")
    roff_escape("${help}" help_roff)
    string(APPEND page ".SS skinscreen ${c}\n.nf\n${help_roff}\n.fi\n")
endforeach()
string(APPEND page ".SH EXIT STATUS
0 on success, 1 on failure (the message on standard error says what was wrong), 2 on a usage error.
.SH SEE ALSO
.BR skinscreen\\-studio (1);
the user guide, calibration guide and machine setup in the documentation.
")
file(WRITE "${OUT}.part" "${page}")
file(RENAME "${OUT}.part" "${OUT}")
