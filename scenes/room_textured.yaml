# Writes scenes/room_textured.yaml: the room of scenes/default.yaml with textures a feature detector can use.
#
# The geometry and the landmarks are default.yaml's (the landmarks only serve the `visible` column and the
# other sources; `epipoles.source: images` never reads them). Every surface gets its own "dead leaves" image
# (scenes/textures/leaves_*.png, tests/render/make_textures.cpp): discs and rectangles at every scale, no two
# places alike. The default room's checkers and stripes repeat every cell: a descriptor matches any of their
# cells equally well, so that room is the repetitive-texture case (README, Pixels in the loop).
# Each box becomes its four vertical faces as quads (the renderer puts one image on every face of a box, and two
# faces seen at once would then look alike): faces towards -z and +z take leaves_box<N>a.png, the two others
# leaves_box<N>b.png (opposite faces are never seen together). The ground would tile one image every cell_m
# (a repetitive floor): it is off, and six quads of 8 m x 15 m with their own images cover x in [-8, 8],
# z in [-25, 20].
name: room_textured
background: [0.8, 0.85, 0.9]
ground: {enabled: false}
landmark_color: [1, 0.1, 0.1]
landmarks:
  - [-7, -2.5, 19.95]
  - [-4, -2.5, 19.95]
  - [-7, -0.5, 19.95]
  - [-4, -0.5, 19.95]
  - [-1.5, -3, 19.95]
  - [1.5, -3, 19.95]
  - [-1.5, -1, 19.95]
  - [1.5, -1, 19.95]
  - [4, -2.5, 19.95]
  - [7, -2.5, 19.95]
  - [4, -0.5, 19.95]
  - [7, -0.5, 19.95]
  - [-7.95, -2.5, 15.5]
  - [-7.95, -2.5, 18.5]
  - [-7.95, -0.5, 15.5]
  - [-7.95, -0.5, 18.5]
  - [7.95, -2.5, 18.5]
  - [7.95, -2.5, 15.5]
  - [7.95, -0.5, 18.5]
  - [7.95, -0.5, 15.5]
  - [-3.961, -1, 8.552]
  - [-2.552, -1, 8.039]
  - [-3.961, 0.5, 8.552]
  - [-2.552, 0.5, 8.039]
  - [-2.039, -1, 9.448]
  - [-2.039, 0.5, 9.448]
  - [1.793, -1.5, 10.775]
  - [3.725, -1.5, 11.293]
  - [1.793, 0.5, 10.775]
  - [3.725, 0.5, 11.293]
  - [1.275, -1.5, 12.707]
  - [1.275, 0.5, 12.707]
  - [0.104, -0.5, 6.377]
  - [0.923, -0.5, 5.804]
  - [0.104, 0.5, 6.377]
  - [0.923, 0.5, 5.804]
  - [1.496, -0.5, 6.623]
  - [1.496, 0.5, 6.623]
  - [-6.25, -2, 13.25]
  - [-4.75, -2, 13.25]
  - [-6.25, 0.5, 13.25]
  - [-4.75, 0.5, 13.25]
  - [4.805, -1, 7.513]
  - [5.987, -1, 7.305]
  - [4.805, 0.5, 7.513]
  - [5.987, 0.5, 7.305]
  - [-2.73, -1.5, 12.161]
  - [-1.461, -1.5, 11.57]
  - [-2.73, 0.5, 12.161]
  - [-1.461, 0.5, 11.57]
  - [-0.87, -1.5, 12.839]
  - [-0.87, 0.5, 12.839]
  - [3.122, -1.3, 14.475]
  - [4.625, -1.3, 15.022]
  - [3.122, 0.5, 14.475]
  - [4.625, 0.5, 15.022]
  - [2.575, -1.3, 15.978]
  - [2.575, 0.5, 15.978]
  - [-2, 0.5, 5]
  - [2, 0.5, 5]
  - [-4, 0.5, 7]
  - [4, 0.5, 10]
  - [0, 0.5, 9]
  - [-1, 0.5, 15]
  - [1, 0.5, 17]
  - [-6, 0.5, 11]
  - [-3, 0.5, 6]
  - [3, 0.5, 7]
  - [-5, 0.5, 13]
  - [5, 0.5, 12]
  - [-3, 0.5, 16]
  - [2, 0.5, 9]
quads:
  - {corner_m: [-12, -4.5, 20], u_edge_m: [24, 0, 0], v_edge_m: [0, 5, 0], texture: {image: textures/leaves_wall_back.png}}
  - {corner_m: [-8, -4.5, 3], u_edge_m: [0, 0, 17], v_edge_m: [0, 5, 0], texture: {image: textures/leaves_wall_left.png}}
  - {corner_m: [8, -4.5, 20], u_edge_m: [0, 0, -17], v_edge_m: [0, 5, 0], texture: {image: textures/leaves_wall_right.png}}
  - {corner_m: [-7, -2.5, 19.95], u_edge_m: [3, 0, 0], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_poster1.png}}
  - {corner_m: [-1.5, -3, 19.95], u_edge_m: [3, 0, 0], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_poster2.png}}
  - {corner_m: [4, -2.5, 19.95], u_edge_m: [3, 0, 0], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_poster3.png}}
  - {corner_m: [-7.95, -2.5, 15.5], u_edge_m: [0, 0, 3], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_poster4.png}}
  - {corner_m: [7.95, -2.5, 18.5], u_edge_m: [0, 0, -3], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_poster5.png}}
  - {corner_m: [-3.96128, -1, 8.55175], u_edge_m: [1.40954, 0, -0.51303], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box1a.png}}
  - {corner_m: [-2.03872, -1, 9.44825], u_edge_m: [-1.40954, 0, 0.51303], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box1a.png}}
  - {corner_m: [-3.44825, -1, 9.96128], u_edge_m: [-0.51303, 0, -1.40954], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box1b.png}}
  - {corner_m: [-2.55175, -1, 8.03872], u_edge_m: [0.51303, 0, 1.40954], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box1b.png}}
  - {corner_m: [1.79289, -1.5, 10.7753], u_edge_m: [1.93185, 0, 0.517638], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box2a.png}}
  - {corner_m: [3.20711, -1.5, 13.2247], u_edge_m: [-1.93185, 0, -0.517638], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box2a.png}}
  - {corner_m: [1.27526, -1.5, 12.7071], u_edge_m: [0.517638, 0, -1.93185], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box2b.png}}
  - {corner_m: [3.72474, -1.5, 11.2929], u_edge_m: [-0.517638, 0, 1.93185], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box2b.png}}
  - {corner_m: [0.103636, -0.5, 6.37721], u_edge_m: [0.819152, 0, -0.573576], v_edge_m: [0, 1, 0], texture: {image: textures/leaves_box3a.png}}
  - {corner_m: [1.49636, -0.5, 6.62279], u_edge_m: [-0.819152, 0, 0.573576], v_edge_m: [0, 1, 0], texture: {image: textures/leaves_box3a.png}}
  - {corner_m: [0.677212, -0.5, 7.19636], u_edge_m: [-0.573576, 0, -0.819152], v_edge_m: [0, 1, 0], texture: {image: textures/leaves_box3b.png}}
  - {corner_m: [0.922788, -0.5, 5.80364], u_edge_m: [0.573576, 0, 0.819152], v_edge_m: [0, 1, 0], texture: {image: textures/leaves_box3b.png}}
  - {corner_m: [-6.25, -2, 13.25], u_edge_m: [1.5, 0, 0], v_edge_m: [0, 2.5, 0], texture: {image: textures/leaves_box4a.png}}
  - {corner_m: [-4.75, -2, 14.75], u_edge_m: [-1.5, 0, 0], v_edge_m: [0, 2.5, 0], texture: {image: textures/leaves_box4a.png}}
  - {corner_m: [-6.25, -2, 14.75], u_edge_m: [0, 0, -1.5], v_edge_m: [0, 2.5, 0], texture: {image: textures/leaves_box4b.png}}
  - {corner_m: [-4.75, -2, 13.25], u_edge_m: [0, 0, 1.5], v_edge_m: [0, 2.5, 0], texture: {image: textures/leaves_box4b.png}}
  - {corner_m: [4.80493, -1, 7.5133], u_edge_m: [1.18177, 0, -0.208378], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box5a.png}}
  - {corner_m: [6.19507, -1, 8.4867], u_edge_m: [-1.18177, 0, 0.208378], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box5a.png}}
  - {corner_m: [5.0133, -1, 8.69507], u_edge_m: [-0.208378, 0, -1.18177], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box5b.png}}
  - {corner_m: [5.9867, -1, 7.30493], u_edge_m: [0.208378, 0, 1.18177], v_edge_m: [0, 1.5, 0], texture: {image: textures/leaves_box5b.png}}
  - {corner_m: [-2.73025, -1.5, 12.1614], u_edge_m: [1.26883, 0, -0.591666], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box6a.png}}
  - {corner_m: [-0.869752, -1.5, 12.8386], u_edge_m: [-1.26883, 0, 0.591666], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box6a.png}}
  - {corner_m: [-2.13858, -1.5, 13.4302], u_edge_m: [-0.591666, 0, -1.26883], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box6b.png}}
  - {corner_m: [-1.46142, -1.5, 11.5698], u_edge_m: [0.591666, 0, 1.26883], v_edge_m: [0, 2, 0], texture: {image: textures/leaves_box6b.png}}
  - {corner_m: [3.12186, -1.3, 14.4746], u_edge_m: [1.50351, 0, 0.547232], v_edge_m: [0, 1.8, 0], texture: {image: textures/leaves_box7a.png}}
  - {corner_m: [4.07814, -1.3, 16.5254], u_edge_m: [-1.50351, 0, -0.547232], v_edge_m: [0, 1.8, 0], texture: {image: textures/leaves_box7a.png}}
  - {corner_m: [2.57463, -1.3, 15.9781], u_edge_m: [0.547232, 0, -1.50351], v_edge_m: [0, 1.8, 0], texture: {image: textures/leaves_box7b.png}}
  - {corner_m: [4.62537, -1.3, 15.0219], u_edge_m: [-0.547232, 0, 1.50351], v_edge_m: [0, 1.8, 0], texture: {image: textures/leaves_box7b.png}}
  - {corner_m: [-8, 0.5, -25], u_edge_m: [8, 0, 0], v_edge_m: [0, 0, 15], texture: {image: textures/leaves_floor1.png}}
  - {corner_m: [0, 0.5, -25], u_edge_m: [8, 0, 0], v_edge_m: [0, 0, 15], texture: {image: textures/leaves_floor2.png}}
  - {corner_m: [-8, 0.5, -10], u_edge_m: [8, 0, 0], v_edge_m: [0, 0, 15], texture: {image: textures/leaves_floor3.png}}
  - {corner_m: [0, 0.5, -10], u_edge_m: [8, 0, 0], v_edge_m: [0, 0, 15], texture: {image: textures/leaves_floor4.png}}
  - {corner_m: [-8, 0.5, 5], u_edge_m: [8, 0, 0], v_edge_m: [0, 0, 15], texture: {image: textures/leaves_floor5.png}}
  - {corner_m: [0, 0.5, 5], u_edge_m: [8, 0, 0], v_edge_m: [0, 0, 15], texture: {image: textures/leaves_floor6.png}}
