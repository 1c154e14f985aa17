# expect: bad/empty.yaml: empty scenario
