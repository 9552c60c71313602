# scenario tests: each folder under tests/scenarios runs the binary on small .properties files
