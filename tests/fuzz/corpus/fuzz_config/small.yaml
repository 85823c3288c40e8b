sensor:
  mount: [0, 0, 1.73, 0, 0, 0]
ground:
  method: refined
