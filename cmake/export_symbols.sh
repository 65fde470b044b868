#!/usr/bin/env bash
# export_symbols.sh OUT.map OBJECT...
# Writes a linker version script that exports walkmate's public symbols (functions, variables,
# vtables and type info in namespace walkmate) and hides the rest, including the internals: the
# namespaces walkmate::*_detail, walkmate::*::detail, walkmate::yaml and walkmate::svg, and the
# pimpl classes (::Impl::).
set -euo pipefail
out=$1; shift
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
nm --defined-only --extern-only --format=posix "$@" 2>/dev/null \
  | awk 'NF >= 2 && $2 ~ /^[TDBRVWu]$/ {print $1}' | sort -u > "$tmp"
{
  echo "{"
  echo "  global:"
  paste "$tmp" <(c++filt < "$tmp") | awk -F'\t' '
    {
      name = $2
      sub(/^(typeinfo name for |typeinfo for |vtable for |VTT for |construction vtable for [^ ]* |guard variable for |non-virtual thunk to |virtual thunk to )/, "", name)
      head = name
      sub(/\(.*/, "", head)                     # the qualified name before its parameters
      sub(/^.* (walkmate::)/, "\\1", head)      # a template function: its return type first
      if (head !~ /^walkmate::/) next
      if (head ~ /^walkmate::([A-Za-z0-9_]*_detail|yaml|svg)::/ || head ~ /::(detail|Impl)::/) next
      print "    " $1 ";"
    }'
  echo "  local: *;"
  echo "};"
} > "$out"
