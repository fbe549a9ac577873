env:
  max_steps: 100
ppo:
  learning_rate: 3.0e-4
  clip: 0.2
detect:
  detector: cnn
