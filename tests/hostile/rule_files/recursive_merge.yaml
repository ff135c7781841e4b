schema_version: 1
defaults: &d
  unit: m
  <<: *d
