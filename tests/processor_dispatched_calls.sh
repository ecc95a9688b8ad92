#!/usr/bin/env bash
# Fails when farlab's own libraries call a glibc libm function that chooses its code by the
# processor (an FMA or an SSE2 path, whose last bits can differ), or calls one that does (log10):
# exp, log, pow, the trigonometric functions and their float forms. farlab calls
# sim/portable_math.h instead (docs/reliability.md).
# The exact ones stay allowed: sqrt, floor, ceil, rint, trunc, fma give the correctly rounded
# result on every path.
#   processor_dispatched_calls.sh LIBRARY...
# Prints one line per library and function it calls, and exits 1 if any.
set -euo pipefail

(($#)) || {
  echo "processor_dispatched_calls: no library to check" >&2
  exit 2
}
dispatched='^(exp|expf|exp2|exp2f|expm1|expm1f|log|logf|log2|log2f|log10|log10f|log1p|log1pf|pow|powf|sin|sinf|cos|cosf|sincos|sincosf|tan|tanf|atan|atanf|atan2|atan2f|asin|asinf|acos|acosf|sinh|sinhf|cosh|coshf|tanh|tanhf)$'
found=0
for library in "$@"; do
  [[ -f $library ]] || {
    echo "processor_dispatched_calls: $library: no such file" >&2
    exit 2
  }
  while read -r name; do
    echo "$library: calls $name"
    found=1
  done < <(nm -u "$library" | awk '{ print $NF }' | sed 's/@.*//' | grep -E "$dispatched" | sort -u)
done
if ((found)); then
  echo "processor_dispatched_calls: use farlab::portable (sim/portable_math.h) instead" >&2
  exit 1
fi
echo "processor_dispatched_calls: none in $# librar(ies)"
