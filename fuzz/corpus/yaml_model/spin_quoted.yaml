"name": 'model C, spin'
wheelset:
  ? mass
  : 1568
  yaw_inertia: +656.
  r0: .4566
  l0: 7.175E-1
  axle_load: 0
contact:
  conicity: 0
  a: 5.667e-3
  b: 4.284e-3
  c11: 4.523
  c22: 4.121
  c23: 1.861
  c33: 0.996
  nu: -0.5
suspension: {spacing: 1.8, k1x: 1e5, c1x: 10, k1y: 2e5, c1y: 1}
options:
  gravitational_stiffness: true
  spin: true
