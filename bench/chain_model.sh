#!/bin/sh
# Writes a model file of N revolute pendulum links in a chain (block-style YAML, the style of
# examples/models/double_pendulum.yaml) to standard output, for timing the model reader and
# `heavesim dynamics` at scale (bench/README.md, "Model files at scale"):
#   bench/chain_model.sh 10000 > /tmp/chain10000.yaml
#   /usr/bin/time -v build/app/heavesim dynamics /tmp/chain10000.yaml > /dev/null
set -eu
n="${1:?usage: chain_model.sh N}"
awk -v n="$n" 'BEGIN {
  print "# chain of " n " revolute links (bench/chain_model.sh)"
  print "gravity: [0, 0, -9.80665]"
  print "bodies:"
  for (k = 0; k < n; ++k) {
    print "  - name: link" k
    print "    parent: " (k ? "link" (k - 1) : "world")
    print "    joint:"
    print "      type: revolute"
    print "      axis: [0, 1, 0]"
    print "      position: [0, 0, " (k ? "-1.0" : "0") "]"
    print "      damping: 0.05            # N m s/rad"
    print "    mass: 1.0                  # kg"
    print "    com: [0, 0, -0.5]          # m"
    print "    inertia: [0.083333, 0.083333, 0.001, 0, 0, 0]   # kg m^2 about the COM"
  }
}'
