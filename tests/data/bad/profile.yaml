scenario:
  duration: 1
  speed:
    mode: profile
    profile: [[0, 0], [2, 10], [1.5, 20]]
