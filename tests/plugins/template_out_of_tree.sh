#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, builds plugins/template against it the way a
# plugin author would (its own CMake project, find_package(m3plan)), and checks that the
# installed m3plan loads the installed built-ins and the new plugin.
#   template_out_of_tree.sh <m3plan build dir> <template source dir> <scratch dir>
set -euo pipefail
build="$1" template="$2" scratch="$3"
rm -rf "$scratch"
mkdir -p "$scratch"
prefix="$scratch/prefix"
cmake --install "$build" --prefix "$prefix" > "$scratch/install.log"
cp -r "$template" "$scratch/template"   # a copy, as docs/plugins.md tells users to make
cmake -S "$scratch/template" -B "$scratch/template-build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$scratch/configure.log"
cmake --build "$scratch/template-build" > "$scratch/build.log"
listing="$(M3PLAN_PLUGIN_PATH="$scratch/template-build" "$prefix/bin/m3plan" plugins)"
echo "$listing"
grep -q "^metric   dexterity_formation_obstacle .*$prefix/lib/m3plan/plugins/" <<<"$listing"
grep -q "^metric   joint_limit_margin .*0\.1\.0 .*$scratch/template-build/m3plan_metric_joint_limit_margin.so" <<<"$listing"
if grep -q "^rejected" <<<"$listing"; then echo "unexpected rejection"; exit 1; fi
echo "template plugin built out of tree and loaded"
