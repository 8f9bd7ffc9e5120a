%YAML:1.0
---
comment: "Ideal rectified simulator rig: make_ideal_stereo_rig(640, 480, hfov_deg = 50, baseline_m = 0.24); no distortion, principal point at the image centre, right camera at +0.24 m along x (T = -baseline)."
image_width: 640
image_height: 480
K1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.8624221456305872e+02, 0., 3.1950000000000000e+02, 0.,
       6.8624221456305872e+02, 2.3950000000000000e+02, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
K2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 6.8624221456305872e+02, 0., 3.1950000000000000e+02, 0.,
       6.8624221456305872e+02, 2.3950000000000000e+02, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -2.3999999999999999e-01, 0., 0. ]
