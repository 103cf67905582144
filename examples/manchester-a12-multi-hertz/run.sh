#!/bin/sh
# Example: the Manchester contact benchmark, case A1.2 (y = 0 ... 10 mm with
# yaw 0 ... -24 mrad), multi-Hertz load sharing: every contact point that the
# elastic approach closes gets a Hertz ellipse, the wheelset's height and roll
# balance the 20 kN axle load (S1002 on UIC60-MB generated, benchmark wheelset
# and track, E = 2.1e11 Pa, nu = 0.28; options.txt).  Steps 0 and 10 load a
# second point on a wheel; steps 13-15 are vertical-only (steep flange).
#
# usage (CTest runs it from this folder): sh run.sh <wheelrail binary> <scratch dir>
#
# Compared with answer/A1.2_multi-hertz.csv (9 significant digits): numbers
# within 1e-6 relative plus 1e-9 absolute in the column's unit; the
# equilibrium is solved to 1e-9 W, which moves forces by < 1e-8 relative and
# the pose by < 1e-12 m, so 1e-6 is room for compilers and libm; text columns
# exactly (the number of rows, i.e. of loaded patches, too).
set -eu
bin=$1
out=$2
rm -rf "$out/mb"
mkdir -p "$out"
# shellcheck disable=SC2046
"$bin" manchester $(cat options.txt) -o "$out/mb"
sh ../compare.sh answer/A1.2_multi-hertz.csv "$out/mb/A1.2_multi-hertz.csv" 1e-9 1e-6
