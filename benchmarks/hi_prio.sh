#!/bin/bash
# Run a wall-time measurement ("$@") at high priority on a shared machine:
#     setsid benchmarks/hi_prio.sh python benchmarks/bench_planner.py ...
# setsid gives the command its own session, hence its own scheduler autogroup; this script
# sets that autogroup's nice to -15 and the command's nice to -10, so that it gets about one
# core whatever else runs (the other sessions at autogroup nice 0). Needs root for both;
# without it the command runs at normal priority (nice prints a warning). Say "high
# priority" and the load beside every number measured this way.
echo -15 > /proc/self/autogroup 2>/dev/null
exec nice -n -10 "$@"
