# A parametric semi-submersible for `heavesim hydro hull` (see hydro/README.md, "Hull builder").
# VolturnUS-S-like: a central column and three outer columns from the keel through the waterline,
# three pontoons on the keel from the central column to the outer ones. SI units (m).
# The pontoons here are 8 m wide: a pontoon must be narrower than both columns it joins
# (the real VolturnUS-S pontoons, 12.5 m, are wider than its 10 m central column).
draft: 20.0           # keel depth below the still-water plane, m
pontoon_height: 7.0   # common height of the pontoons, standing on the keel, m
panel_size: 2.0       # target panel size, m (--panel-size overrides)
columns:
  - {name: centre, shape: circle, x: 0.0, y: 0.0, radius: 5.0, z_top: 15.0}
  - {name: a, shape: circle, x: -51.75, y: 0.0, radius: 6.25, z_top: 15.0}
  - {name: b, shape: circle, x: 25.875, y: 44.8168, radius: 6.25, z_top: 15.0}
  - {name: c, shape: circle, x: 25.875, y: -44.8168, radius: 6.25, z_top: 15.0}
pontoons:
  - {from: centre, to: a, width: 8.0}
  - {from: centre, to: b, width: 8.0}
  - {from: centre, to: c, width: 8.0}
