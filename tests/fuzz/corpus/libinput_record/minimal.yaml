version: 1
devices:
- evdev:
    name: "minimal"
    codes: {0: [0], 3: [47, 53, 54, 57]}
    absinfo: {47: [0, 9, 0, 0, 0], 53: [0, 799, 0, 0, 10], 54: [0, 479, 0, 0, 10], 57: [0, 65535, 0, 0, 0]}
    properties: [1]
  events:
  - evdev: &f
    - [0, 1, 3, 57, 7]
    - [0, 1, 3, 53, 100]
    - [0, 1, 0, 0, 0]
  - evdev: *f
  - libinput:
    - {time: 0.1, type: TOUCH_DOWN}
