#!/bin/sh
# Example: the Manchester contact benchmark, case A1.1 (lateral displacement
# 0 ... 10 mm in 0.5 mm steps, no yaw), Hertz model on the rigid contact
# points: S1002 on UIC60-MB (generated), benchmark wheelset and track, axle
# load 20 kN, E = 2.1e11 Pa, nu = 0.28 (options.txt; [MCB-Spec] sec. 6.1).
#
# usage (CTest runs it from this folder): sh run.sh <wheelrail binary> <scratch dir>
#
# Compared with answer/A1.1_hertz.csv (9 significant digits): numbers within
# 1e-6 relative plus 1e-9 absolute (in the column's unit: for values that are
# zero up to rounding, e.g. the roll of the centred wheelset); the statics and
# Hertz's solution are closed forms on the rigid contact (solved to 1e-11 m),
# so 1e-6 leaves ample room for compilers and libm; text columns (case,
# model, side, balance) exactly.  report.md holds the computer and the
# timing, the patch file the strips of the ellipses: not compared.
set -eu
bin=$1
out=$2
rm -rf "$out/mb"
mkdir -p "$out"
# shellcheck disable=SC2046
"$bin" manchester $(cat options.txt) -o "$out/mb"
sh ../compare.sh answer/A1.1_hertz.csv "$out/mb/A1.1_hertz.csv" 1e-9 1e-6
