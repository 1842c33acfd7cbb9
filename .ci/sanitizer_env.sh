# Sourced by .ci/sanitize.sh (and by hand before running build-asan's tests or fuzzers): the sanitizers'
# run-time options. Leaks are reported at exit except those .ci/lsan.supp lists (inside Mesa and
# fontconfig, each with its reason); UBSan prints the stack and stops at the first report.
# strict_string_checks stays off: assimp's OBJ parser calls atoi inside a line buffer that ends in '\n' but,
# after a long last line, not in NUL, and that check asks for the NUL although strtol stops at the '\n'.
# Without it ASan still checks every byte the string functions do read.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
