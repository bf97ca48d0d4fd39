schema: https://railtoolkit.org/schema/running-path.json
schema_version: "2022.05"
