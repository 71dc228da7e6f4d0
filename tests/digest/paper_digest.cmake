# The paper scenario's numbers, pinned: runs nhms-run --scenario paper --controller all (real and
# ideal inner loop, in process), hashes each trace CSV and each JSON summary without its wall-time
# fields (wall_time_s, realtime_factor) with SHA-256, and compares with paper.sha256 beside this
# file. A refactor that changes any number of any trace fails here, naming the output.
#
#   cmake -DNHMS_RUN=build/bin/nhms-run -DDIGESTS=tests/digest/paper.sha256 -DWORK_DIR=/tmp/d
#         [-DUPDATE=ON] -P tests/digest/paper_digest.cmake
#
# UPDATE=ON rewrites paper.sha256 from this build (see paper.sha256 for when that is right).

cmake_minimum_required(VERSION 3.19)

foreach(var NHMS_RUN DIGESTS WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "paper_digest.cmake: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK_DIR})

# name -> the nhms-run flags after --scenario paper --controller all
set(runs real ideal)
set(flags_real "")
set(flags_ideal --ideal-inner-loop)

set(actual "")
foreach(run IN LISTS runs)
  set(csv ${WORK_DIR}/paper_${run}.csv)
  execute_process(
    COMMAND ${NHMS_RUN} --scenario paper --controller all ${flags_${run}} --csv ${csv} --json
    OUTPUT_VARIABLE json ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nhms-run (${run} inner loop) exited ${rc}: ${err}")
  endif()
  # Wall time and what is derived from it differ run to run; every other field is pinned.
  string(REGEX REPLACE "\"(wall_time_s|realtime_factor)\":[-+0-9.eE]+,?" "" json "${json}")
  file(SHA256 ${csv} csv_digest)
  string(SHA256 json_digest "${json}")
  string(APPEND actual "${csv_digest}  paper_${run}.csv\n${json_digest}  paper_${run}.json\n")
endforeach()

file(READ ${DIGESTS} stored_text)
string(REGEX REPLACE "#[^\n]*\n" "" stored "${stored_text}")
if(UPDATE)
  string(REGEX MATCHALL "#[^\n]*\n" header "${stored_text}")
  string(JOIN "" header ${header})
  file(WRITE ${DIGESTS} "${header}${actual}")
  message(STATUS "paper_digest: wrote ${DIGESTS}")
  return()
endif()
if(NOT stored STREQUAL actual)
  string(REPLACE "\n" ";" stored_lines "${stored}")
  string(REPLACE "\n" ";" actual_lines "${actual}")
  set(changed "")
  foreach(line IN LISTS actual_lines)
    if(line AND NOT line IN_LIST stored_lines)
      string(REGEX REPLACE "^[0-9a-f]+  " "" name "${line}")
      list(APPEND changed ${name})
    endif()
  endforeach()
  message(FATAL_ERROR "the paper scenario's outputs changed: ${changed} (this build's are in "
                      "${WORK_DIR}; stored digests ${DIGESTS}). If the change is meant, update "
                      "the digests as that file says.")
endif()
message(STATUS "paper_digest: all outputs match ${DIGESTS}")
