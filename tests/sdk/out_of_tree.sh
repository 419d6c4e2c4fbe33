#!/bin/sh
# The SDK end to end, as an engine developer outside crossdyn's tree would
# use it: install crossdyn to a prefix, move the prefix (a relocated install
# must keep working), build examples/out-of-tree-adapter against it with
# find_package(crossdyn), run its conformance tests (the plugin passes; a
# deliberate inertia error fails, naming the check), list it through
# CROSSDYN_PLUGIN_PATH and run it in a validation suite.
#   out_of_tree.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
mv "$work/prefix" "$work/moved"
crossdyn=$work/moved/bin/crossdyn

cmake -S "$src/examples/out-of-tree-adapter" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/moved" \
  >"$work/configure.log"
cmake --build "$work/example" >"$work/build.log"
ctest --test-dir "$work/example" --output-on-failure

CROSSDYN_PLUGIN_PATH=$work/example "$crossdyn" engines | grep '^toychain:euler'
CROSSDYN_PLUGIN_PATH=$work/example "$crossdyn" validate "$src/examples/out-of-tree-adapter/suite.yaml" \
  --junit "$work/suite.xml"
rm -rf "$work"
