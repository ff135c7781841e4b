schema_version: 1
name: &loop [1, *loop]
