# libinput record
# Hand-written: a `libinput record --all` style file with a keyboard first and
# a touchscreen second, a --with-libinput block, comments, and the absinfo
# of a 200 x 100 mm panel (5 units/mm). One finger: (100,100) -> (120,110), up.
version: 1
ndevices: 2
libinput:
  version: "1.22.1"
  git: "unknown"
system:
  os: "debian:12"
  kernel: "6.1.0-13-amd64"
  dmi: "dmi:synthetic"
devices:
- node: /dev/input/event3
  evdev:
    # Name: AT Translated Set 2 keyboard
    name: "AT Translated Set 2 keyboard"
    id: [17, 1, 1, 43841]
    codes:
      0: [0, 1, 4, 17, 20] # EV_SYN
      1: [1, 2, 3, 4, 5] # EV_KEY
    properties: []
  events: []
- node: /dev/input/event7
  evdev:
    # Name: Synthetic "Touch" Panel
    # Size in mm: 200x100
    name: "Synthetic \"Touch\" Panel"
    id: [24, 1267, 9999, 256]
    codes:
      0: [0, 1, 2, 3] # EV_SYN
      1: [330] # EV_KEY
      3: [0, 1, 47, 53, 54, 57] # EV_ABS
    absinfo:
      0: [0, 999, 0, 0, 5]
      1: [0, 499, 0, 0, 5]
      47: [0, 9, 0, 0, 0]
      53: [0, 999, 0, 0, 5]
      54: [0, 499, 0, 0, 5]
      57: [0, 65535, 0, 0, 0]
    properties: [1]
  udev:
    properties:
    - ID_INPUT=1
    - ID_INPUT_TOUCHSCREEN=1
  quirks: []
  events:
  # Current time is 10:11:12
  - evdev:
    - [  3, 500000,   3,  47,     0] # EV_ABS / ABS_MT_SLOT 0
    - [  3, 500000,   3,  57,    42] # EV_ABS / ABS_MT_TRACKING_ID 42
    - [  3, 500000,   3,  53,   100] # EV_ABS / ABS_MT_POSITION_X 100
    - [  3, 500000,   3,  54,   100] # EV_ABS / ABS_MT_POSITION_Y 100
    - [  3, 500000,   1, 330,     1] # EV_KEY / BTN_TOUCH 1
    - [  3, 500000,   0,   0,     0] # ------------ SYN_REPORT (0) ---------- +0ms
  - libinput:
    - {time: 3.500000, type: TOUCH_DOWN, seat_slot: 0}
  - evdev:
    - [  3, 508000,   3,  53,   120]
    - [  3, 508000,   3,  54,   110]
    - [  3, 508000,   0,   0,     0]
  - evdev:
    - [  3, 516000,   3,  57
