schema: https://railtoolkit.org/schema/rolling-stock.json
schema_version: "2022.05"
trains: [ {name: t
vehicles: x: y
