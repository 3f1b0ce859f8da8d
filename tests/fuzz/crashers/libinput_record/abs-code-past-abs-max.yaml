version: 1
devices:
- evdev:
    codes: {3: [53, 54]}
    absinfo: {53: [0, 9, 0, 0, 0], 54: [0, 9, 0, 0, 0]}
  events:
  - evdev:
    - [0, 0, 3, 767, 1]
