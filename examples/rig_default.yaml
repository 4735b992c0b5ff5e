# heavesim rig scenario (every key: docs/scenario.md). SI units; all keys optional.
platform:
  mode: prescribed            # prescribed: heave = RAO x wave | hydrodynamic: floating platform body
  heave_rao: 0.1491          # platform heave amplitude / wave amplitude, m/m (prescribed)
  rao_period: 10            # wave period heave_rao was given for, s (warning at another period)
  rao_file: none           # prescribed: 6-DOF RAO table (CSV of heavesim hydro rao; path relative to this file) | none: heave_rao
  phase: 0                 # rad (heave_rao: of the heave; rao_file, hydrodynamic: of the wave)
  ramp_duration: 60        # smooth start of the motion (hydrodynamic: of the wave), s
  crown_height: 70         # hydrodynamic and rao_file: crown block at mid-stroke above the still-water plane, m
  radiation: state-space     # hydrodynamic: state-space | convolution (heavesim platform only) | none
  dofs: [surge, sway, heave, roll, pitch, yaw]  # free DOFs, the others held (heavesim platform, hydro rao; the rig: all six)
  hydrostatics: linear       # hydrodynamic: linear | nonlinear (hull mesh)
  database: bundled        # hydrodynamic: WAMIT .1 (.3, .hst beside it) | bundled (VolturnUS-S)
  mesh: bundled            # hydrodynamic, nonlinear hydrostatics: hull .gdf | bundled
  mass: 20635300        # hydrodynamic: total mass carried by the hull, kg
  displaced_volume: 20132  # hydrodynamic: at the reference draft, m^3 (buoyancy rho g V)
  centre_of_mass: [0, 0, -9.058976608045437]  # body frame (origin: WAMIT reference point), m
  inertia: [16260763105.46801, 16260763105.46801, 23667000000, 0, 0, 0]  # [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass, kg m^2
  linear_damping: [348639.4106461947, 348640.48908975965, 1464645.714417691, 1112094434.5017147, 1112048792.0654933, 779896890.0741853]  # 6 (diagonal) or 36, WAMIT order: N s/m, N s, N m s/m, N m s/rad
  quadratic_damping: [0, 0, 0, 0, 0, 0]  # diagonal: N s^2/m^2, N m s^2/rad^2
  stiffness: [91273.58426983003, 91273.86660569512, 0, 0, 0, 306264792.5518234]  # station keeping, 6 or 36: N/m, N/rad, N m/m, N m/rad
  pretension: 0  # heavesim platform: constant vertical force, N | auto (balances weight and buoyancy)
  initial_displacement: [0, 0, 0, 0, 0, 0]  # heavesim platform: m, rad
waves:
  enabled: true             # false: platform at rest (static balance)
  amplitude: 4              # regular wave amplitude, m
  period: 10                # s
  heading: 0                # hydrodynamic and rao_file: propagation direction from the x axis, rad
  type: regular              # regular | irregular | elevation_file
  ramp_duration: platform    # raised-cosine ramp of the sea, s (platform: platform.ramp_duration with its shape)
  spectrum: jonswap            # irregular: jonswap | pierson-moskowitz
  hs: 4                     # irregular: significant wave height, m
  tp: 10                    # irregular: peak period, s
  gamma: 3.3                 # irregular, jonswap: peak enhancement, 1..20
  seed: 1                    # irregular: random phases and frequencies (std::mt19937_64)
  components: 200            # irregular: number of wave components
  omega_min: auto             # irregular: lowest frequency, rad/s (auto: 0.5 x peak, within the database's range)
  omega_max: auto             # irregular, elevation_file: highest frequency, rad/s (auto: 5 x peak / all bins, within the database's range)
  elevation_file: none        # elevation_file: CSV of t (s), elevation at the origin (m)
dsc:                       # drill string compensator: two cylinders on one gas circuit
  piston_area: 0.018594696    # A_C of each cylinder, m^2 (calibrated)
  cylinder_gas_volume: 0     # gas in each cylinder at mid-stroke, m^3
  vessel_volumes: [16.55]    # air pressure vessels at factor 1, m^3
  apv_factor: 1             # multiplies the vessel volumes, -
  polytropic_exponent: 1.4  # n, 1 (isothermal) .. 1.4 (adiabatic)
  reference_pressure: 0     # p_G0 at mid-stroke, Pa (0: static balance)
  initial_stroke: 0         # s(0), crown block above mid-stroke, m
geometry:                  # platform frame, origin: crown-block pin at mid-stroke, m
  cylinder_crown_pin_x: 1
  cylinder_offset: 1.4200017   # derrick pin outward of the crown pin (calibrated)
  cylinder_height: 12       # derrick pin below the crown pin at mid-stroke
  rocker_derrick_pin_x: 6
  rocker_derrick_pin_z: -0.95328786
  rocker_crown_pin_x: 1.5
  rocker_crown_pin_z: 0
  rocker_lower_length: 4
  rocker_upper_length: 4
end_stops:                 # on the stroke (crown block relative to the derrick)
  lower_limit: -3.81         # m
  upper_limit: 3.81          # m
  stiffness: 1000000000          # N/m
  damping: 10000000            # N s/m
  damping_depth: 0.001       # m
friction:                  # seal friction of each cylinder (Stribeck, smoothed)
  enabled: false
  coulomb_fraction: 0.02     # Coulomb force / static axial load of the cylinder, -
  static_ratio: 1.5          # breakaway / Coulomb, -
  stribeck_velocity: 0.01    # m/s
  viscous_coefficient: 20000 # N s/m
  smoothing_velocity: 0.0025 # m/s
ahc:                       # active heave compensator on the earth-fixed crown-block heave
  enabled: false
  force_limit: 200000        # N
  actuator_time_constant: 0.05 # s
  bandwidth: 0.5            # PD tuning on the moving mass, Hz (0: the gains below)
  damping_ratio: 0.7        # -
  proportional_gain: 0      # N/m (bandwidth 0 only)
  integral_gain: 0          # N/(m s)
  derivative_gain: 0        # N s/m (bandwidth 0 only)
  feedforward_position_gain: 0      # N/m
  feedforward_velocity_gain: 0      # N s/m
  feedforward_acceleration_gain: 0  # kg
  anti_windup_time: 0       # s (0: off)
  friction_compensation: 0  # gain on the seal friction model, - (0: off, 1: cancelled)
drill_string:              # string in mud below the hook
  model: rigid            # rigid: bodies fixed below the crown block | elastic: axial lumped masses on the drill line
  drill_pipe: {length: 1200, linear_mass: 35, steel_area: 0.003403}
  heavy_weight_pipe: {length: 200, linear_mass: 73.4, steel_area: 0.008107}
  drill_collars: {length: 100, linear_mass: 223, steel_area: 0.02842}
  steel_density: 7850      # kg/m^3
  mud_density: 1438        # kg/m^3
  elastic:                 # used with model: elastic
    segments: 200           # N lumped segments (>= 1 per non-empty section)
    youngs_modulus: 200000000000   # steel E, Pa
    drill_line_stiffness: 29000000  # crown block to travelling block, N/m
    drill_line_damping: 0      # N s/m
    linear_drag: 5            # mud drag, N s/m per m of string
    quadratic_drag: 1.4       # N s^2/m^2 per m of string
    rayleigh_alpha: 0         # mass-proportional damping, 1/s
    rayleigh_beta: 0          # Kelvin-Voigt (stiffness-proportional) damping, s
    bottom: off_bottom        # off_bottom (free bit) | on_bottom (bit-rock contact)
    bottom_mass: 0            # tip mass at the bit, kg
    weight_on_bit: 0          # static weight on bit (on_bottom), N
    contact_stiffness: 50000000  # bit-rock contact, N/m
    contact_damping: 0        # N s/m
masses:                    # kg
  crown_block: 34000
  ahc_rod: 2000
  cylinder_tube: 2000       # each
  cylinder_rod: 1500        # each
  rocker_link: 250          # each of four
  top_drive: 40000
  travelling_block: 30000
gravity: 9.80665           # m/s^2
water_density: 1025        # sea water, kg/m^3 (hydrodynamic platform)
water_depth: database         # m | infinite | database (WAMIT .out beside the .1; bundled: 200): wave numbers away from the origin
simulation:
  duration: 600              # s
  output_step: 0.05           # s
  analysis_start: 120        # steady-state window for the amplitudes starts here, s
  max_output_rows: 5000000   # refuse runs with more output rows (duration / output_step)
integrator:
  method: auto          # auto (cvode-bdf for the rig, cvode-adams for heavesim platform) | rk4 | cvode-adams | cvode-bdf | ida
  rtol: 1e-08                # CVODE / IDA relative tolerance
  atol: 1e-09                # CVODE / IDA absolute tolerance (state units)
  rk4_step: 0.001           # s
  max_step: 0              # CVODE / IDA maximum step, s (0: unlimited)
  max_steps: 1000000         # CVODE / IDA maximum internal steps per output interval
  linear_solver: auto       # Newton-matrix solver of cvode-bdf and ida: auto (klu for the platform alone, dense for the rig) | dense | klu (sparse pattern, colored differences)
  multiplier_atol: 1      # ida: absolute tolerance of the multipliers lambda (N, N m) and mu (m, rad)
  nonlinear_convergence: 0.03  # ida: Newton convergence coefficient, -
  max_order: 0             # CVODE maximum order (0: 5 BDF, 12 Adams)
  stability_limit_detection: false  # CVODE BDF: lower the order on weakly damped oscillatory modes
  baumgarte_alpha: 2       # constraint stabilisation, 1/s
  baumgarte_beta: 2        # 1/s
checks:                    # ratings and thresholds of the run's warnings (summary.json warnings, status)
  gas_pressure_rating: 0   # Pa (0: 1.5 x reference pressure)
  cylinder_force_rating: 0 # N per cylinder (0: 1.5 x static cylinder force)
  ahc_saturation_fraction: 0.05  # largest fraction of the window with the AHC at its limit, -
  transient_fraction: 0.1   # largest low-frequency / whole crown-block peak to peak, -
outputs:
  timeseries: true          # write timeseries.csv
