#!/bin/sh
# expect_failure.sh [--no-output DIR] PATTERN COMMAND...: passes when COMMAND exits non-zero
# and its output matches the extended regular expression PATTERN. With --no-output, DIR is
# removed first and must not exist afterwards: bad input stops before any output is made.
nodir=
if [ "$1" = "--no-output" ]; then
  nodir=$2
  shift 2
  rm -rf "$nodir"
fi
pattern=$1
shift
out=$("$@" 2>&1)
status=$?
if [ -n "$nodir" ] && [ -e "$nodir" ]; then
  echo "the run stopped, but left output behind in $nodir:"; ls -R "$nodir"; echo "$out"; exit 1
fi
if [ "$status" -eq 0 ]; then
  echo "expected failure, but the command succeeded:"; echo "$out"; exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -e "$pattern"; then
  echo "exit status $status, but the output does not match: $pattern"; echo "$out"; exit 1
fi
echo "failed as expected (status $status): $(printf '%s\n' "$out" | grep -E -e "$pattern" | head -1)"
