#!/usr/bin/env bash
# A command-line error test of the real executable:
#
#   expect_error.sh EXPECTED_TEXT -- COMMAND [ARGS...]
#
# runs COMMAND (e.g. mpiexec -n 2 wetdem ...) and checks that
#   1. it exits with a non-zero code,
#   2. its stderr holds exactly one line starting with "wetdem: error" -- printed by one rank
#      only -- and that line starts with "wetdem: error:" (not "wetdem: error on rank N", the
#      abort path of an unexpected exception),
#   3. that line contains EXPECTED_TEXT (a fixed string, e.g. the key or the particle id).
# On success the last line printed is "expect_error.sh: OK: <the error line>", which is what
# the ctest entries match with PASS_REGULAR_EXPRESSION; on failure it explains what was wrong
# and exits 1.
set -u

if [ $# -lt 3 ] || [ "$2" != "--" ]; then
    echo "usage: expect_error.sh EXPECTED_TEXT -- COMMAND [ARGS...]" >&2
    exit 2
fi
expected="$1"
shift 2

tmp=$(mktemp -d "${TMPDIR:-/tmp}/expect_error.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT

echo "expect_error.sh: $*"
"$@" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?

show() {
    echo "---- stdout ----"; cat "$tmp/stdout"
    echo "---- stderr ----"; cat "$tmp/stderr"
    echo "----------------"
}
fail() { show; echo "expect_error.sh: FAILED: $*"; exit 1; }

[ "$rc" -ne 0 ] || fail "the command exited with code 0; a non-zero code was expected"
n_lines=$(grep -c '^wetdem: error' "$tmp/stderr")
[ "$n_lines" -eq 1 ] || fail "stderr has $n_lines lines starting with 'wetdem: error' (expected exactly 1, printed by one rank)"
line=$(grep '^wetdem: error' "$tmp/stderr")
case "$line" in
    "wetdem: error: "*) ;;
    *) fail "the error line does not start with 'wetdem: error: ': $line" ;;
esac
grep -qF -- "$expected" <<<"$line" || fail "the error line does not mention '$expected': $line"
if grep -q '^wetdem: error' "$tmp/stdout"; then fail "an error line went to stdout"; fi

echo "expect_error.sh: exit code $rc"
echo "expect_error.sh: OK: $line"
exit 0
