/* illinois.c -- the Illinois variant of regula falsi (wheelrail/integrate.h):
 * the bracket's end on the new value's side moves to it; when the same end
 * moves twice in a row, the other end's function value is halved, which
 * restores superlinear convergence where plain regula falsi keeps one end
 * fixed (Dowell & Jarratt, BIT 11 (1971) 168-174).  Used by the zero-crossing
 * events and by the analysis layer's critical speed from the decrement. */
#include "wheelrail/integrate.h"

double wr_illinois_point(const wr_illinois *s) {
  return s->a + s->fa * (s->b - s->a) / (s->fa - s->fb);
}

void wr_illinois_update(wr_illinois *s, double c, double fc) {
  if ((fc > 0.0) == (s->fa > 0.0)) {
    s->a = c;
    s->fa = fc;
    if (s->side == -1) {
      s->fb *= 0.5;
    }
    s->side = -1;
  } else {
    s->b = c;
    s->fb = fc;
    if (s->side == 1) {
      s->fa *= 0.5;
    }
    s->side = 1;
  }
}
