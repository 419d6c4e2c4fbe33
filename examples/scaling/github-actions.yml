# A sharded crossdyn sweep as a GitHub Actions matrix (docs/scaling.md).
# Copy to .github/workflows/crossdyn-sweep.yml. Each matrix job builds
# crossdyn (ccache keeps that short), runs one shard and uploads its
# results; the merge job joins them, uploads the merged results and report,
# and fails if a check failed. SHARDS must list 1..N for the N in --shard.
name: crossdyn-sweep
on:
  workflow_dispatch:
    inputs:
      suite: {description: "suite file", default: "suites/full.yaml"}
env:
  SUITE: ${{ inputs.suite || 'suites/full.yaml' }}
  SHARDS: 4
jobs:
  shard:
    runs-on: ubuntu-24.04
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - name: Dependencies
        run: sudo ./scripts/install-deps.sh
      - name: Build
        run: |
          cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
          cmake --build build -j"$(nproc)"   # crossdyn and every engine plugin
      - name: Shard ${{ matrix.shard }} of ${{ env.SHARDS }}
        run: CROSSDYN=build/crossdyn CROSSDYN_JOBS="$(nproc)" examples/scaling/shard.sh "$SUITE" out "${{ matrix.shard }}/$SHARDS"
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: out/
  merge:
    needs: shard
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@v4
      - name: Dependencies
        run: sudo ./scripts/install-deps.sh
      - name: Build
        run: |
          cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
          cmake --build build -j"$(nproc)" --target crossdyn
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: out/
          merge-multiple: true
      - name: Merge
        run: CROSSDYN=build/crossdyn examples/scaling/merge.sh out
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: crossdyn-merged
          path: |
            out/merged/
            out/report/
