/* geometry/geom_internal.h -- the wheelset-on-track object and the silhouette
 * evaluation shared by the search and the strip sampler (not public).
 *
 * Everything on one side is computed in that side's "side-local track frame":
 * the track frame for the right side, its mirror image y -> -y for the left.
 * There the left wheel and rail look exactly like right ones, and the pose
 * (y, yaw, roll) becomes (s y, s yaw, s roll) with s = -1 for the left side
 * (a reflection conjugates rotations about z and x into their inverses). */
#ifndef WR_GEOM_INTERNAL_H
#define WR_GEOM_INTERNAL_H

#include "profile/profile_internal.h"
#include "wheelrail/geometry.h"

/* The pose range the solves accept (validated at the API) */
#define WR_GEOM_MAX_ROLL 0.3 /* |roll| [rad] */
#define WR_GEOM_PREV 8       /* contacts per side kept from the last solves (warm starts) */

typedef struct side_data {
  wr_profile *wheel, *rail; /* owned local copies (rail re-origined at its top) */
  double sign;              /* +1 right, -1 left */
  double q0;  /* lateral position of the wheel's local origin from the wheelset centre [m] */
  double yr0; /* lateral position of the rail's local origin (side-local track) [m] */
  /* top envelope of the rail: e_z[k] = min z of the rail at y = e_y0 + k e_h (local) */
  size_t ne;
  double e_y0, e_h;
  double *e_z, *e_s;
  double *e_d; /* e_z[k + 1] - e_z[k]; INFINITY where either is (the scan's form) */
  /* the rail parameter exactly at y = e_y0 + k e_h on the envelope's branch and
   * ds/dy there (NaN where unknown): the cubic Hermite start of
   * wr_geom_rail_at's Newton iteration (its first evaluation usually meets
   * the 1e-13 m test) */
  double *e_sx, *e_sp;
  /* the wheel at the knots, for the scan: axial position q, radius r, and
   * u = N_q / N_r of the outward normal (NaN where the meridian is vertical
   * or overhanging: no silhouette point) */
  double *kq, *kr, *ku;
  int kmono; /* q increases strictly over the knots [kv0, kv1] and u is finite there */
  size_t kv0, kv1;
  double krmin, krmax; /* range of r over the knots */
  /* the flange (wr_flange_zone): wheel-local y of the flank's steepest point,
   * of the start of its tip and of its apex (-INFINITY: no flange found) */
  double fl_steep, fl_tip, fl_apex;
  double *wt, *wz; /* scan scratch: envelope coordinate and Z per knot */
  /* the silhouette at the knots before roll and translation (Yw, Zw of
   * wr_geom_sil_eval) for the side-local yaw whose cos, sin are kcy, ksy:
   * the scan's yaw-dependent part, kept while the yaw does not change (the
   * file comment of search.c, step 1) */
  double *kYw, *kZw;
  double kcy, ksy;
  size_t kc0, kc1; /* the knots [kc0, kc1) that hold them */
} side_data;

/* A rail's pose (wr_rail_pose) in its side-local frame: the rail's nominal
 * points p map to rot(phi) (p - o) + o + (dy, dz), o = (yr0, 0) its nominal
 * origin, rot(a)(y, z) = (y cos a - z sin a, y sin a + z cos a) (the roll of
 * sil_to_track).  The search works in the rail's nominal frame, where its
 * top envelope was built: the wheel's pose is expressed relative to the rail
 * (wr_geom_pose_side), and the reported rail points and angles are turned
 * back (rail_to_track in search.c). */
typedef struct rail_tf {
  int moved;     /* any displacement or roll (0: the nominal rail, bit for bit) */
  int rolled;    /* phi != 0 */
  double dy, dz; /* side-local displacement of the origin [m] */
  double phi;    /* side-local roll [rad] */
  double c, s;   /* cos, sin of phi */
} rail_tf;

/* The flange zone (wr_flange_zone) of a contact at wheel-local y. */
int wr_geom_flange_zone(const side_data *sd, double y_wheel);

/* The side-local form of a rail pose (sign: +1 right, -1 left). */
void wr_geom_rail_tf(rail_tf *t, double sign, const wr_rail_pose *rp);

struct wr_geom {
  side_data sd[2];
  wr_rail_pose rails[2]; /* current rail poses (wr_geom_set_rails) */
  rail_tf rt[2];         /* their side-local forms */
  wr_wheelset_params ws;
  wr_track_params tr;
  wr_geom_options opt;
  double r0;
  double zc0;
  double last_roll, last_y, last_yaw, last_zc;
  int have_last;
  double last2_roll, last2_y, last2_yaw; /* the solve before the last */
  int have_last2;
  int prev_n[2]; /* contacts of the last solve: warm start of the next */
  double prev_s[2][WR_GEOM_PREV];
  double prev_fs[2][WR_GEOM_PREV]; /* their d^2 gap / ds^2 (refine's secant slope) */
  int prev2_n[2];                  /* the contacts of the solve before (sweep extrapolation) */
  double prev2_s[2][WR_GEOM_PREV];
  double fol_s[2][WR_GEOM_PREV],
      fol_fs[2][WR_GEOM_PREV]; /* wr_geom_follow's last points and their slopes */
};

/* A point of the silhouette, continuous in the wheel profile parameter s,
 * in the side-local track frame at pose (yl = side-local lateral displacement,
 * cr/sr = cos/sin of side-local roll, zc); yaw enters via cy/sy/ty = cos, sin,
 * tan of the side-local yaw. */
typedef struct sil_point {
  int ok;        /* 0 when no point of this wheel circle has n_x = 0 */
  double Y, Z;   /* position (side-local track frame) [m] */
  double dY, dZ; /* derivatives with respect to s */
  double Yw, Zw; /* before roll and translation (wheelset frame) */
  double lead;   /* x relative to the wheel centre [m] */
  double xt;     /* x in the track frame (relative to the axle centre) [m] */
  double sin_theta;
  double q, r;         /* axial position and radius */
  wr_profile_point pp; /* the profile point */
  double y1, z1;       /* profile derivative d(y, z)/ds (wr_geom_sil_cross) */
} sil_point;

typedef struct pose {
  double yl, zc;     /* side-local lateral displacement, centre height */
  double cr, sr;     /* cos, sin of side-local roll */
  double cy, sy, ty; /* cos, sin, tan of side-local yaw */
} pose;

void wr_geom_pose_init(pose *p, double sign, double y, double yaw, double zc, double roll);
/* The wheelset pose (y, yaw, zc, roll in the track system) relative to the
 * rail of side sd placed by t: the pose of wr_geom_pose_init for the nominal
 * rail (the same numbers when t->moved is 0). */
void wr_geom_pose_side(pose *p, const side_data *sd, const rail_tf *t, double y, double yaw,
                       double zc, double roll);
/* hint: segment index guess, updated (in/out) */
void wr_geom_sil_eval(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                      size_t *hint, sil_point *o);

/* For the strips' crossings: ok, Y, Z, dY, dZ, q, r, lead and the profile
 * derivative y1, z1 of wr_geom_sil_eval's point (the same numbers), without
 * pp, Yw, Zw, xt, sin_theta.  Returns ok. */
int wr_geom_sil_cross(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                      size_t *hint, sil_point *o);

/* The silhouette point's position Y, Z and its s-derivatives only (what the
 * iterations need; the same numbers as wr_geom_sil_eval).  Returns 1, or 0
 * where there is no silhouette point (sil_point.ok == 0). */
int wr_geom_sil_pos(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                    size_t *hint, double *Y, double *Z, double *dY, double *dZ);

/* Rail top surface at local lateral position yr: parameter, z, slope dz/dy
 * and (dslope not NULL) its derivative d^2z/dy^2.  s is the starting guess on
 * input.  Returns 0, or -1 when yr is off the rail. */
int wr_geom_rail_at(const side_data *sd, double yr, double *s, size_t *hint, double *z,
                    double *slope, double *dslope);

/* wr_geom_sil_pos and the second derivatives d2Y, d2Z with respect to s. */
int wr_geom_sil_pos2(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                     size_t *hint, double *Y, double *Z, double *dY, double *dZ, double *d2Y,
                     double *d2Z);

#endif
