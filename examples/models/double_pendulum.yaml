# A double pendulum about the y axis: uniform rods of 1 m and 2 kg / 1 kg.
# heavesim dynamics examples/models/double_pendulum.yaml --q 0.3,-0.7 --v 0.1,0.2
gravity: [0, 0, -9.80665]
bodies:
  - name: upper
    parent: world
    joint: {type: revolute, axis: [0, 1, 0]}
    mass: 2.0                     # kg
    com: [0, 0, -0.5]             # m, body frame
    inertia: [0.16667, 0.16667, 0.0, 0, 0, 0]   # kg m^2 about the COM (thin rod m L^2/12)
  - name: lower
    parent: upper
    joint: {type: revolute, axis: [0, 1, 0], position: [0, 0, -1.0], damping: 0.05}
    mass: 1.0
    com: [0, 0, -0.5]
    inertia: [0.083333, 0.083333, 0.0, 0, 0, 0]
