schema: https://railtoolkit.org/schema/running-path.json
schema_version: "2022.05"
paths:
  - name: p
    id: p
    points_of_interest:
      - [1000, signal, front]
      - [6000, platform end, rear]
    characteristic_sections:
      - [0, 100, 0
      - [2000, 120, 5]
      - [5000, 100, -2]
      - [10000, 100, 0]
