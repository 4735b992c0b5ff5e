# The 12,000 m drill string of heave_rig.md as an elastic string in the rig (issue 7's comparison
# case, bench/README.md "Elastic drill string in the rig"). Every other key: the built-in default
# (docs/scenario.md). 60 s simulated (20 s ramp) to keep the integrator comparison short.
platform:
  ramp_duration: 20
drill_string:
  model: elastic
  drill_pipe: {length: 12000}
  elastic:
    segments: 400
    # Kelvin-Voigt structural damping of the steel pipe: damping ratio beta w / 2 = 0.3 % at the
    # first axial mode (0.61 rad/s); the discretisation's highest modes are over-damped.
    rayleigh_beta: 0.01
simulation:
  duration: 60
  output_step: 0.1
  analysis_start: 30
integrator:
  linear_solver: klu
