#!/usr/bin/env bash
# Fails when farlab's own machine code holds an approximate floating-point instruction: the
# reciprocal and reciprocal square root estimates (rcp, rsqrt in their SSE, VEX, EVEX and FP16
# forms, AVX-512ER's exp2, 3DNow!'s pfrcp/pfrsqrt), whose result bits are the processor's own, so
# that one seed would give other numbers on another machine (docs/reliability.md).
#   approximate_instructions.sh [--not-ours ARCHIVE]... FILE...
#   FILE              a library, object or program to disassemble (objdump -d, names demangled)
#   --not-ours ARCH   a third-party static library linked into the programs: its functions are
#                     not farlab's, and their hits are counted apart, not failed
# Prints one line per function that holds one (file, function, instructions) and exits 1 if any.
set -euo pipefail

not_ours=()
files=()
while (($#)); do
  case $1 in
    --not-ours)
      not_ours+=("$2")
      shift 2
      ;;
    *)
      files+=("$1")
      shift
      ;;
  esac
done
((${#files[@]})) || {
  echo "approximate_instructions: no file to check" >&2
  exit 2
}

# Function names defined in the third-party libraries, one a line (nm -C prints address, type, name).
excluded=$(mktemp)
trap 'rm -f "$excluded"' EXIT
for archive in "${not_ours[@]}"; do
  nm -C --defined-only "$archive" 2>/dev/null | awk '$2 ~ /^[TtWw]$/ { sub(/^[^ ]+ [^ ]+ /, ""); print }'
done | sort -u >"$excluded"

found=0
for file in "${files[@]}"; do
  [[ -f $file ]] || {
    echo "approximate_instructions: $file: no such file" >&2
    exit 2
  }
  report=$(objdump -d -C --no-show-raw-insn "$file" | awk -v file="$file" -v excluded="$excluded" '
    BEGIN { while ((getline name < excluded) > 0) skip[name] = 1 }
    # A function starts with "ADDRESS <NAME>:".
    /^[0-9a-f]+ <.*>:$/ { fn = substr($0, index($0, "<") + 1); fn = substr(fn, 1, length(fn) - 2); first = 1; skip_to = ""; next }
    {
      split($0, column, "\t")
      split(column[2], word, " ")
      # clang'"'"'s -fsanitize=function opens a function with a jmp over its type signature, data
      # that objdump decodes as instructions (an "rcpps" among them): skip to the jmp'"'"'s target.
      address = column[1]
      gsub(/[ :]/, "", address)
      if (skip_to != "") {
        if (address != skip_to) next
        skip_to = ""
      }
      if (first) {
        first = 0
        if (word[1] == "jmp") { skip_to = word[2]; next }
      }
      if (word[1] ~ /^v?(rsqrt|rcp)(ps|ss|pd|sd|ph|sh|14ps|14ss|14pd|14sd|28ps|28ss|28pd|28sd)$/ ||
          word[1] ~ /^vexp2p[sd]$/ || word[1] ~ /^pf(rcp|rsqrt)/) {
        if (fn in skip) theirs[fn] = theirs[fn] " " word[1]
        else ours[fn] = ours[fn] " " word[1]
      }
    }
    END {
      for (fn in ours) print "OURS\t" file ": " fn ":" ours[fn]
      n = 0
      for (fn in theirs) n++
      if (n) print "THEIRS\t" file ": " n " third-party function(s) hold one, not farlab'"'"'s code"
    }')
  while IFS=$'\t' read -r kind line; do
    [[ -n $kind ]] || continue
    echo "$line"
    [[ $kind == OURS ]] && found=1
  done <<<"$report"
done
if ((found)); then
  echo "approximate_instructions: farlab's own code holds approximate instructions (see docs/reliability.md)" >&2
  exit 1
fi
echo "approximate_instructions: none in farlab's own functions of ${#files[@]} file(s)"
