# model B of [MontenegroCalcada2023] sec. 4.3
name: B
wheelset:
  mass: 1568          # kg
  yaw_inertia: 656    # kg m^2
  r0: 0.4566          # m
  l0: 0.7175          # m
  axle_load: 98915    # N
contact:
  conicity: 0.025
  a: 5.667e-3
  b: 4.284e-3
  c11: 4.523
  c22: 4.121
  c23: 1.861
  c33: 0.996
  E: 2.1e11
  nu: 0.28
  mu: 0.3
suspension:
  spacing: 1.8
  k1x: 135e3
  c1x: 0
  k1y: 250e3
  c1y: 0
options:
  gravitational_stiffness: false
  spin: false
