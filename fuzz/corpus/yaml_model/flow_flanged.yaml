%YAML 1.1
---
wheelset: {mass: 1568, yaw_inertia: 656, r0: 0.4566, l0: 0.7175, axle_load: 98915}
contact: {conicity: 0.025, a: 5.667e-3, b: 4.284e-3, c11: 4.523, c22: 4.121}
flange:
  enabled: true
  gap: 0.008
  stiffness: 14.6e6
...
