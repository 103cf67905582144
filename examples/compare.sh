#!/bin/sh
# compare.sh -- compare a CSV result with its committed answer file.
#
# usage: sh compare.sh ANSWER RESULT ABS REL
#
# Both files must have the same number of lines and, line by line, the same
# number of comma-separated fields.  A field that is a number in both files
# passes when |a - b| <= ABS + REL * max(|a|, |b|); any other field (text,
# empty) must be identical.  Lines starting with '#' are compared as text.
# Prints every mismatch (up to 20) with line number and column name from
# the first line, and exits 1 if there is any; 2 on usage errors.
# POSIX sh and awk only.
if [ $# -ne 4 ]; then
  echo "usage: sh compare.sh ANSWER RESULT ABS REL" >&2
  exit 2
fi
for f in "$1" "$2"; do
  if [ ! -r "$f" ]; then
    echo "compare.sh: cannot read $f" >&2
    exit 2
  fi
done
awk -v answer="$1" -v result="$2" -v abstol="$3" -v reltol="$4" '
function isnum(s) {
  return s ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/
}
function fabs(x) { return x < 0 ? -x : x }
function report(msg) {
  bad++
  if (bad <= 20) {
    print "compare.sh: " msg
  }
}
BEGIN {
  bad = 0
  n = 0
  worst = 0
  while ((ra = (getline la < answer)) > 0) {
    rb = (getline lb < result)
    n++
    if (rb <= 0) {
      report("line " n ": missing in " result)
      break
    }
    if (n == 1) {
      nh = split(la, hdr, ",")
    }
    if (la ~ /^#/ || lb ~ /^#/) {
      if (la != lb) {
        report("line " n ": comment lines differ")
      }
      continue
    }
    na = split(la, fa, ",")
    nb = split(lb, fb, ",")
    if (na != nb) {
      report("line " n ": " na " fields in the answer, " nb " in the result")
      continue
    }
    for (i = 1; i <= na; i++) {
      name = (i <= nh) ? hdr[i] : ("field " i)
      if (isnum(fa[i]) && isnum(fb[i])) {
        a = fa[i] + 0
        b = fb[i] + 0
        m = fabs(a) > fabs(b) ? fabs(a) : fabs(b)
        d = fabs(a - b)
        tol = abstol + reltol * m
        if (tol > 0 && d / tol > worst) {
          worst = d / tol
        }
        if (d > tol) {
          report("line " n ", " name ": " fa[i] " (answer) vs " fb[i] " (result), |diff| " d " > " tol)
        }
      } else if (fa[i] != fb[i]) {
        report("line " n ", " name ": \"" fa[i] "\" (answer) vs \"" fb[i] "\" (result)")
      }
    }
  }
  if ((getline lb < result) > 0) {
    report("the result has more lines than the answer (" n ")")
  }
  if (bad > 0) {
    print "compare.sh: " bad " mismatch(es) between " answer " and " result
    exit 1
  }
  printf "compare.sh: %s matches %s: %d lines, largest |diff| / tolerance %.3g (abs %s, rel %s)\n", result, answer, n, worst, abstol, reltol
  exit 0
}'
