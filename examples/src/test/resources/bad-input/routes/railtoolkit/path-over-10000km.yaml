schema: https://railtoolkit.org/schema/running-path.json
schema_version: "2022.05"
paths:
  - name: p
    id: p
    characteristic_sections:
      - [-9000000, 100, 0]
      - [0, 100, 0]
      - [9000000, 100, 0]
