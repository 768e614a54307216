#!/bin/bash
# Run "$@" pinned to CPU 1 beside a `yes` pinned there at the same priority, so that it
# gets about half a core (a machine that gives the process less than a core), e.g.
#     flock /work/bench.lock setsid benchmarks/hi_prio.sh benchmarks/half_core.sh \
#         python benchmarks/seed_phases.py --worlds switchback --budget 5 --seeds 0 1 2
taskset -c 1 yes > /dev/null &
hog=$!
taskset -c 1 "$@"
rc=$?
kill "$hog"
exit $rc
