scenario:
  duration: 1
  speed: {v: 10, v_kmh: 36}
