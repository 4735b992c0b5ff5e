# A free-floating box (6-DOF free joint, unit quaternion) with a pendulum hanging below it.
# q = (x, y, z, qw, qx, qy, qz, theta); v = (omega_body, v_body, theta_dot)
gravity: [0, 0, -9.80665]
bodies:
  - name: box
    parent: world
    joint: {type: free}
    mass: 100.0
    com: [0, 0, 0]
    inertia: [10, 20, 25, 0, 0, 0]
  - name: pendulum
    parent: box
    joint: {type: revolute, axis: [1, 0, 0], position: [0, 0, -0.5]}
    mass: 5.0
    com: [0, 0, -1.0]
    inertia: [0.1, 0.1, 0.01, 0, 0, 0]
