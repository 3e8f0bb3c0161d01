# Sourced (not run) by scripts/sanitize and by any other script that runs the sanitizer build:
#   source scripts/sanitize_env.sh
# Defines where the ASan + UBSan build lives, exports the sanitizer and Open MPI options, and
# provides sanitize_check LOG RC, the one rule that decides whether a sanitized run passed.
#   WETDEM_SANITIZE_BUILD   the build directory (build-sanitize/ of the checkout)
#   WETDEM_SANITIZE_WETDEM  the sanitized wetdem executable
#   WETDEM_SANITIZE_TESTS   the sanitized unit_tests executable
# The options:
#   ASAN_OPTIONS   detect_leaks=1: LeakSanitizer runs at exit of every process (exit code 23).
#                  halt_on_error=1, abort_on_error=0: the first report ends the process with a
#                  non-zero exit code (no core dump). fast_unwind_on_malloc=0: full allocation
#                  stacks through Open MPI's frame-pointer-less libraries, so that .ci/lsan.supp
#                  can recognise an allocation made inside them.
#   LSAN_OPTIONS   suppressions=.ci/lsan.supp (leaks of the MPI stack only, see that file);
#                  print_suppressions=0 keeps the logs to real reports.
#   UBSAN_OPTIONS  halt_on_error=1, print_stacktrace=1: fatal with a stack (the build already has
#                  -fno-sanitize-recover=all; this keeps a report fatal in any build).
#   OMPI_MCA_btl_vader_single_copy_mechanism=none: no cross-memory-attach copies between ranks
#                  (as every ctest entry sets); ASan cannot see into another process's memory.
_wetdem_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export WETDEM_SANITIZE_BUILD="${_wetdem_root}/build-sanitize"
export WETDEM_SANITIZE_WETDEM="${WETDEM_SANITIZE_BUILD}/wetdem"
export WETDEM_SANITIZE_TESTS="${WETDEM_SANITIZE_BUILD}/tests/unit_tests"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:fast_unwind_on_malloc=0"
export LSAN_OPTIONS="suppressions=${_wetdem_root}/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# no binding: Open MPI would bind every 1-rank run to core 0, and runs side by side share it
export OMPI_MCA_hwloc_base_binding_policy=none
export OMPI_MCA_btl_vader_single_copy_mechanism=none
unset _wetdem_root

# The lines by which ASan, LSan and UBSan announce a report.
WETDEM_SANITIZE_REPORT_PATTERN='ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:|SUMMARY: (Address|UndefinedBehavior|Leak)Sanitizer'

# sanitize_check LOG RC: 0 when the run that wrote LOG (stdout + stderr) exited with RC = 0 and
# LOG holds no sanitizer report; otherwise print why (and the first report lines) and return 1.
sanitize_check() {
    local log="$1" rc="$2" reports
    reports="$(grep -E -c "${WETDEM_SANITIZE_REPORT_PATTERN}" "${log}" || true)"
    if [[ "${rc}" == 0 && "${reports}" == 0 ]]; then
        return 0
    fi
    echo "sanitize: FAILED: ${log}: exit code ${rc}, ${reports} sanitizer report line(s)" >&2
    grep -E -A12 "${WETDEM_SANITIZE_REPORT_PATTERN}" "${log}" | head -60 >&2 || true
    return 1
}
