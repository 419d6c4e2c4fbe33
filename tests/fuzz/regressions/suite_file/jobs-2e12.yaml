model: ../models/arm3.yaml
jobs: 2e12
engines: [analytic:rk4]
scenarios: []
