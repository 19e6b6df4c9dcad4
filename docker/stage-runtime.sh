#!/usr/bin/env bash
# Lays out the runtime image's /opt/m3plan from an install prefix (`cmake --install`): only the
# server, the CLI, libm3plan_core, the built-in plugins and the configs, plus
# share/m3plan/runtime-packages.txt, the Debian packages that provide the shared libraries those
# need (found with ldd and dpkg). The Dockerfile's builder stage and CI's staging test both run it,
# so the image holds exactly what CI started and planned with.
#   docker/stage-runtime.sh <install prefix> <runtime directory>
set -euo pipefail
prefix="$1" out="$2"
rm -rf "$out"
mkdir -p "$out/bin" "$out/lib/m3plan" "$out/share/m3plan"
cp -a "$prefix/bin/m3plan-server" "$prefix/bin/m3plan" "$out/bin/"
cp -a "$prefix"/lib/libm3plan_core.so* "$out/lib/"
cp -a "$prefix/lib/m3plan/plugins" "$out/lib/m3plan/"
cp -a "$prefix/share/m3plan/configs" "$out/share/m3plan/"

# Every shared library the binaries and plugins load, outside the runtime directory itself.
missing=$(for f in "$out"/bin/* "$out"/lib/m3plan/plugins/*.so; do ldd "$f"; done | grep "not found" || true)
if [ -n "$missing" ]; then
  echo "stage-runtime: unresolved libraries:" >&2
  echo "$missing" >&2
  exit 1
fi
libraries=$(for f in "$out"/bin/* "$out"/lib/*.so* "$out"/lib/m3plan/plugins/*.so; do ldd "$f"; done |
  awk '/=> \// {print $3}' | grep -v "^$out" | sort -u)
# dpkg knows a file by the path its package installed: ask for the paths ldd gave, then for the
# real paths of those it did not know (one dpkg call each: dpkg -S is slow per call).
owners=$(dpkg -S $libraries 2>/dev/null || true)
unknown=()
for l in $libraries; do grep -q ": $l\$" <<< "$owners" || unknown+=("$(readlink -f "$l")"); done
if [ ${#unknown[@]} -gt 0 ]; then
  owners+=$'\n'$(dpkg -S "${unknown[@]}" 2>/dev/null || true)
  for l in "${unknown[@]}"; do
    grep -q ": $l\$" <<< "$owners" || { echo "stage-runtime: no Debian package provides $l" >&2; exit 1; }
  done
fi
packages=($(awk -F': ' 'NF > 1 {sub(/:.*/, "", $1); print $1}' <<< "$owners" | tr ',' '\n' | tr -d ' '))
# The pictures' font: Cairo finds it through fontconfig at run time, ldd cannot see it.
printf '%s\n' "${packages[@]}" fonts-dejavu-core | sort -u > "$out/share/m3plan/runtime-packages.txt"
echo "stage-runtime: $out ($(wc -l < "$out/share/m3plan/runtime-packages.txt") runtime packages)"
