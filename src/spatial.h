// torquesize (private): small fixed-size linear algebra. 3-vectors, 3 x 3 row-major matrices and
// spatial vectors [angular; linear] (6), written out by hand for speed.
#ifndef TS_SPATIAL_H
#define TS_SPATIAL_H

#include <math.h>
#include <string.h>

// res = a x b
static inline void ts_v3_cross(double res[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

static inline double ts_v3_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double ts_v3_norm(const double a[3]) { return sqrt(ts_v3_dot(a, a)); }

// res = a / |a|, scaled first so that neither tiny nor huge components overflow; a != 0
static inline void ts_v3_unit(double res[3], const double a[3]) {
  double s = fmax(fabs(a[0]), fmax(fabs(a[1]), fabs(a[2])));
  double b[3] = {a[0] / s, a[1] / s, a[2] / s};
  double n = ts_v3_norm(b);
  res[0] = b[0] / n, res[1] = b[1] / n, res[2] = b[2] / n;
}

// res = a + s b
static inline void ts_v3_axpy(double res[3], const double a[3], double s, const double b[3]) {
  res[0] = a[0] + s * b[0];
  res[1] = a[1] + s * b[1];
  res[2] = a[2] + s * b[2];
}

// res = R v
static inline void ts_m3_mulv(double res[3], const double R[9], const double v[3]) {
  double x = R[0] * v[0] + R[1] * v[1] + R[2] * v[2];
  double y = R[3] * v[0] + R[4] * v[1] + R[5] * v[2];
  double z = R[6] * v[0] + R[7] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

// res = R' v
static inline void ts_m3_tmulv(double res[3], const double R[9], const double v[3]) {
  double x = R[0] * v[0] + R[3] * v[1] + R[6] * v[2];
  double y = R[1] * v[0] + R[4] * v[1] + R[7] * v[2];
  double z = R[2] * v[0] + R[5] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

// res = A B (res may not alias A or B)
static inline void ts_m3_mul(double res[9], const double A[9], const double B[9]) {
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      res[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    }
  }
}

// res = A' B (res may not alias A or B)
static inline void ts_m3_tmul(double res[9], const double A[9], const double B[9]) {
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      res[3 * i + j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
    }
  }
}

static inline void ts_m3_identity(double R[9]) {
  static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  memcpy(R, I, sizeof I);
}

// rotations about the coordinate axes
static inline void ts_m3_rotx(double R[9], double a) {
  double c = cos(a), s = sin(a);
  double M[9] = {1, 0, 0, 0, c, -s, 0, s, c};
  memcpy(R, M, sizeof M);
}
static inline void ts_m3_roty(double R[9], double a) {
  double c = cos(a), s = sin(a);
  double M[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  memcpy(R, M, sizeof M);
}
static inline void ts_m3_rotz(double R[9], double a) {
  double c = cos(a), s = sin(a);
  double M[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  memcpy(R, M, sizeof M);
}

// R = Rz(yaw) Ry(pitch) Rx(roll), rpy = [roll, pitch, yaw]
static inline void ts_m3_rpy(double R[9], const double rpy[3]) {
  double Rz[9], Ry[9], Rx[9], tmp[9];
  ts_m3_rotz(Rz, rpy[2]);
  ts_m3_roty(Ry, rpy[1]);
  ts_m3_rotx(Rx, rpy[0]);
  ts_m3_mul(tmp, Rz, Ry);
  ts_m3_mul(R, tmp, Rx);
}

// res = R Rz(q), given c = cos q and s = sin q (res may alias R)
static inline void ts_m3_mul_rotz(double res[9], const double R[9], double c, double s) {
  for (int i = 0; i < 3; i++) {
    double x = R[3 * i], y = R[3 * i + 1];
    res[3 * i] = c * x + s * y;
    res[3 * i + 1] = -s * x + c * y;
    res[3 * i + 2] = R[3 * i + 2];
  }
}

// symmetric 3 x 3 from ixx iyy izz ixy ixz iyz
static inline void ts_m3_from_inertia6(double I[9], const double v[6]) {
  I[0] = v[0];
  I[4] = v[1];
  I[8] = v[2];
  I[1] = I[3] = v[3];
  I[2] = I[6] = v[4];
  I[5] = I[7] = v[5];
}

// Rigid-body parameters (m, h = m c, I about the origin) moved from a child frame into its
// parent, the child's pose being (R, p): h' = R h + m p,
// I' = R I R' + (2 h_A . p + m |p|^2) 1 - (h_A p' + p h_A' + m p p'), h_A = R h.
// res = R I R' for a symmetric I (res may alias I)
static inline void ts_m3_rotate_sym(double res[9], const double R[9], const double I[9]) {
  double RI[9];
  ts_m3_mul(RI, R, I);
  for (int i = 0; i < 3; i++) {
    for (int j = i; j < 3; j++) {
      res[3 * i + j] = res[3 * j + i] =
          RI[3 * i] * R[3 * j] + RI[3 * i + 1] * R[3 * j + 1] + RI[3 * i + 2] * R[3 * j + 2];
    }
  }
}

// Rigid-body parameters (m, h = m c, I about the origin) moved from a child frame into its
// parent, the child's pose being (R, p): h' = R h + m p,
// I' = R I R' + (2 h_A . p + m |p|^2) 1 - (h_A p' + p h_A' + m p p'), h_A = R h.
static inline void ts_body_transform(double h_out[3], double I_out[9], double m, const double h[3],
                                     const double I[9], const double R[9], const double p[3]) {
  double RIRt[9], hA[3];
  ts_m3_rotate_sym(RIRt, R, I);
  ts_m3_mulv(hA, R, h);
  double d = 2.0 * ts_v3_dot(hA, p) + m * ts_v3_dot(p, p);
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      I_out[3 * i + j] = RIRt[3 * i + j] - (hA[i] * p[j] + p[i] * hA[j] + m * p[i] * p[j]);
    }
    I_out[4 * i] += d;
  }
  for (int i = 0; i < 3; i++) h_out[i] = hA[i] + m * p[i];
}

// sin and cos of x together, with the same result wherever they are computed (one sample or a
// lane of a batch), in straight-line arithmetic the compiler can vectorise. |x| <= 1e5 (joint
// angles): Cody-Waite reduction by pi/2 in three parts and the fdlibm kernels on [-pi/4, pi/4],
// within 2 ulp of the C library (tests/test_dynamics.c); beyond, or not finite, the library's.
#define TS_SINCOS_FAST_MAX 1e5

// The reduction and the kernels of ts_sincos_fast, for x of type T (double, or a vector type whose
// operators act lane by lane): fn = x / (pi/2) rounded to an integer (by the 1.5 * 2^52 trick,
// |x / (pi/2)| < 2^51), sr and cr the sine and cosine of r = x - fn pi/2 (Cody-Waite with pi/2 in
// three parts, then fdlibm's __kernel_sin and __kernel_cos without the tail of r).
#define TS_SINCOS_MAGIC 6755399441055744.0  // 1.5 * 2^52
#define TS_SINCOS_KERNELS(T, x, fn, sr, cr)                                                     \
  T fn = ((x)*6.36619772367581382433e-01 + TS_SINCOS_MAGIC) - TS_SINCOS_MAGIC;                  \
  T sr, cr;                                                                                     \
  {                                                                                             \
    T r_ = (((x)-fn * 1.57079632673412561417e+00) - fn * 6.07710050630396597660e-11) -          \
           fn * 2.02226624879595063154e-21;                                                     \
    T z_ = r_ * r_;                                                                             \
    T ps_ = 8.33333333332248946124e-03 +                                                        \
            z_ * (-1.98412698298579493134e-04 +                                                 \
                  z_ * (2.75573137070700676789e-06 +                                            \
                        z_ * (-2.50507602534068634195e-08 + z_ * 1.58969099521155010221e-10))); \
    sr = r_ + (z_ * r_) * (-1.66666666666666324348e-01 + z_ * ps_);                             \
    T pc_ = z_ * (4.16666666666666019037e-02 +                                                  \
                  z_ * (-1.38888888888741095749e-03 +                                           \
                        z_ * (2.48015872894767294178e-05 +                                      \
                              z_ * (-2.75573143513906633035e-07 +                               \
                                    z_ * (2.08757232129817482790e-09 +                          \
                                          z_ * -1.13596475577881948265e-11)))));                \
    T hz_ = 0.5 * z_, w_ = 1.0 - hz_;                                                           \
    cr = w_ + (((1.0 - w_) - hz_) + z_ * pc_);                                                  \
  }

static inline void ts_sincos_fast(double x, double* s_out, double* c_out) {
  TS_SINCOS_KERNELS(double, x, fn, sr, cr)
  const double magic = TS_SINCOS_MAGIC;
  // the quadrant m = n mod 4 (in doubles, so that the lanes vectorise without integer
  // conversions): sin x = sr, cr, -sr, -cr; cos x = cr, -sr, -cr, sr
  double h = fn * 0.25, rh = (h + magic) - magic;
  double fl = rh > h ? rh - 1.0 : rh;  // floor(n / 4)
  double m = fn - 4.0 * fl;
  int odd = (m == 1.0) | (m == 3.0), neg_s = m >= 2.0, neg_c = (m == 1.0) | (m == 2.0);
  double s = odd ? cr : sr, c = odd ? sr : cr;
  *s_out = neg_s ? -s : s;
  *c_out = neg_c ? -c : c;
}

static inline void ts_sincos(double x, double* s, double* c) {
  if (fabs(x) <= TS_SINCOS_FAST_MAX) {
    ts_sincos_fast(x, s, c);
  } else {
    *s = sin(x);
    *c = cos(x);
  }
}

#endif  // TS_SPATIAL_H
