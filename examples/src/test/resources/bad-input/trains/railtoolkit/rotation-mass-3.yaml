schema: https://railtoolkit.org/schema/rolling-stock.json
schema_version: "2022.05"
trains:
  - name: t
    id: t
    formation: [L, W, W]
vehicles:
  - id: L
    name: loco
    vehicle_type: traction unit
    length: 20
    mass: 80
    mass_traction: 80
    speed_limit: 120
    rotation_mass: 1.09
    base_resistance: 2.5
    rolling_resistance: 1.4
    air_resistance: 6
    a_braking: -0.4
    tractive_effort: [[0, 200000], [50, 150000], [100, 100000]]
  - id: W
    name: wagon
    vehicle_type: freight
    length: 15
    mass: 20
    load_limit: 60
    speed_limit: 100
    base_resistance: 1.4
    air_resistance: 3.9
    rotation_mass: 3
