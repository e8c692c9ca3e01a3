# only one document
sim: {dt_s: 0.01}
---
sim: {dt_s: 0.02}
