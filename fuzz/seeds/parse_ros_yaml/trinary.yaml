image: "maps/m.png"
mode: trinary
resolution: 0.1
origin: [-10.0, -5.5, 0.3]
negate: 1
occupied_thresh: 0.7
free_thresh: 0.25
