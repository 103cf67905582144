#!/bin/sh
# Example: rigid contact geometry of the Manchester benchmark wheelset,
# S1002 wheels on UIC60-MB rails (1:40, the benchmark's UIC60), read from the
# plain profile files in input/ (written by "wheelrail profile generate"),
# at y = -10 ... 10 mm in 0.5 mm steps, no yaw (options.txt).
#
# usage (CTest runs it from this folder): sh run.sh <wheelrail binary> <scratch dir>
#
# Compared with answer/geometry.csv: every numeric column within 1e-6 in the
# file's units (mm, mrad, 1/m for the curvatures), text columns exactly.  The
# search solves the contact conditions to 1e-11 m (gap equality) and 1e-12
# (tangency): 1e-6 mm leaves three orders of magnitude for compilers and
# libm; no position lies within 0.05 mm of a contact jump (docs/geometry.md
# sec. 4: 0.207, 4.846, 6.252 mm), where a rounding could switch the contact.
set -eu
bin=$1
out=$2
mkdir -p "$out"
# shellcheck disable=SC2046
"$bin" geometry $(cat options.txt) --no-plot -o "$out/geometry.csv"
sh ../compare.sh answer/geometry.csv "$out/geometry.csv" 1e-6 0
