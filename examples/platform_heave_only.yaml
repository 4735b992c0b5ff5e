# The bundled VolturnUS-S hull as a bare floating body for a comparison with another code on the
# same WAMIT data (issue 12): no mooring (stiffness 0), no viscous drag (damping 0), the OpenFAST
# VolturnUS-S platform mass, gravity 9.81 m/s^2, water density 1025 kg/m^3, 1 m regular waves
# ramped in over 60 s. Frequency domain: heavesim hydro rao --scenario examples/platform_heave_only.yaml --out DIR
# Time domain: heavesim platform examples/platform_heave_only.yaml --out DIR (keys: docs/scenario.md)
platform:
  database: bundled
  mass: 20252259.3
  linear_damping: [0, 0, 0, 0, 0, 0]
  quadratic_damping: [0, 0, 0, 0, 0, 0]
  stiffness: [0, 0, 0, 0, 0, 0]
  pretension: auto          # (m - rho V) g: the mass does not balance the buoyancy of V = 20132 m^3
  radiation: state-space
  hydrostatics: linear
  ramp_duration: 60
waves:
  amplitude: 1
  period: 10
  heading: 0
gravity: 9.81
water_density: 1025
simulation:
  duration: 600
  output_step: 0.05
  analysis_start: 300
