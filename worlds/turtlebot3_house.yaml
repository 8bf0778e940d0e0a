# turtlebot3_house: ROBOTIS's Gazebo house (turtlebot3_simulations @ e9d809c,
# models/turtlebot3_house/model.sdf) in 2D: every collision box or cylinder whose z range covers
# the LiDAR plane (0.10-0.20 m), from ../shared/reference/worlds.md section 2.1. Door lintels,
# window tops, table tops and shelves lie above the plane and are left out. Mesh-only models
# (mailbox, trash cans, marble table) have no dimensions in the SDF: they are approximated
# below and marked 'approximate: true'.
name: turtlebot3_house
floor: {mu: 0.8}
spawn: [-3.0, 1.0, 0.0]        # ROBOTIS launch/turtlebot3_house.launch
bounds: [-8.0, -5.8, 8.0, 5.8]
obstacles:
  - {type: box, label: "Wall_101/Wall_101_Collision", center: [-0.05, 3.1], size: [4.5, 0.15], yaw: -1.5708}
  - {type: box, label: "Wall_104/Wall_104_Collision_1", center: [2.3, 5.216], size: [0.2675, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_104/Wall_104_Collision_0", center: [2.3, 2.516], size: [3.333, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_106/Wall_106_Collision_1", center: [7.122, -0.175], size: [0.9055, 0.15], yaw: 0}
  - {type: box, label: "Wall_106/Wall_106_Collision_0", center: [5.297, -0.175], size: [0.9445, 0.15], yaw: 0}
  - {type: box, label: "Wall_108/Wall_108_Collision_1", center: [1.969, -0.175], size: [0.8126, 0.15], yaw: 0}
  - {type: box, label: "Wall_108/Wall_108_Collision_0", center: [-2.231, -0.175], size: [5.787, 0.15], yaw: 0}
  - {type: box, label: "Wall_81/Wall_81_Collision", center: [5.078, 5.269], size: [5, 0.15], yaw: 3.1416}
  - {type: box, label: "Wall_82/Wall_82_Collision", center: [1.25, 5.269], size: [2.75, 0.15], yaw: 3.1416}
  - {type: box, label: "Wall_83/Wall_83_Collision_0", center: [-0.056, 5.275], size: [0.162, 0.15], yaw: 3.1416}
  - {type: box, label: "Wall_83/Wall_83_Collision_1", center: [-2.556, 5.275], size: [4.838, 0.15], yaw: 3.1416}
  - {type: box, label: "Wall_84/Wall_84_Collision", center: [-6.2, 5.275], size: [2.75, 0.15], yaw: 3.1416}
  - {type: box, label: "Wall_85/Wall_85_Collision_1", center: [-7.5, 1.997], size: [2.294, 0.15], yaw: -1.5708}
  - {type: box, label: "Wall_85/Wall_85_Collision_0", center: [-7.5, 4.247], size: [2.206, 0.15], yaw: -1.5708}
  - {type: box, label: "Wall_86/Wall_86_Collision_1", center: [-7.5, -1.785], size: [4.431, 0.15], yaw: -1.5708}
  - {type: box, label: "Wall_86/Wall_86_Collision_0", center: [-7.5, 0.715], size: [0.5692, 0.15], yaw: -1.5708}
  - {type: box, label: "Wall_87/Wall_87_Collision", center: [-6.325, -3.925], size: [2.5, 0.15], yaw: 0}
  - {type: box, label: "Wall_88/Wall_88_Collision", center: [-5.152, -1.496], size: [5, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_90/Wall_90_Collision", center: [1.125, 0.925], size: [2.5, 0.15], yaw: 0}
  - {type: box, label: "Wall_91/Wall_91_Collision_0", center: [2.3, 0.927], size: [0.147, 0.15], yaw: -1.5709}
  - {type: box, label: "Wall_91/Wall_91_Collision_1", center: [2.3, -0.148], size: [0.203, 0.15], yaw: -1.5709}
  - {type: box, label: "Wall_92/Wall_92_Collision", center: [3.6, -0.175], size: [2.75, 0.15], yaw: -0}
  - {type: box, label: "Wall_93/Wall_93_Collision", center: [4.9, -2.725], size: [5.25, 0.15], yaw: -1.5708}
  - {type: box, label: "Wall_94/Wall_94_Collision", center: [6.2, -5.275], size: [2.75, 0.15], yaw: 0}
  - {type: box, label: "Wall_95/Wall_95_Collision_0", center: [7.5, -5.054], size: [0.5914, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_95/Wall_95_Collision_1", center: [7.5, -2.429], size: [4.659, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_96/Wall_96_Collision_0", center: [7.5, 0.502], size: [1.503, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_96/Wall_96_Collision_1", center: [7.5, 3.252], size: [3.997, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_98/Wall_98_Collision_0", center: [-7.167, 0.925], size: [0.8158, 0.15], yaw: 0}
  - {type: box, label: "Wall_98/Wall_98_Collision_1", center: [-5.467, 0.925], size: [0.7842, 0.15], yaw: 0}
  - {type: box, label: "Wall_99/Wall_99_Collision_0", center: [-5.15, 1.479], size: [1.258, 0.15], yaw: 1.5708}
  - {type: box, label: "Wall_99/Wall_99_Collision_1", center: [-5.15, 4.937], size: [0.8261, 0.15], yaw: 1.5708}
  - {type: box, label: "bookshelf:link/back", center: [-6.544, 5.2], size: [0.9, 0.01], yaw: 0}
  - {type: box, label: "bookshelf:link/left_side", center: [-6.094, 5], size: [0.02, 0.4], yaw: 0}
  - {type: box, label: "bookshelf:link/right_side", center: [-6.994, 5], size: [0.02, 0.4], yaw: 0}
  - {type: box, label: "bookshelf_0:link/back", center: [4.724, 5.184], size: [0.9, 0.01], yaw: 0}
  - {type: box, label: "bookshelf_0:link/left_side", center: [5.174, 4.984], size: [0.02, 0.4], yaw: 0}
  - {type: box, label: "bookshelf_0:link/right_side", center: [4.274, 4.984], size: [0.02, 0.4], yaw: 0}
  - {type: box, label: "bookshelf_1:link/back", center: [5.644, 5.184], size: [0.9, 0.01], yaw: 0}
  - {type: box, label: "bookshelf_1:link/left_side", center: [6.094, 4.984], size: [0.02, 0.4], yaw: 0}
  - {type: box, label: "bookshelf_1:link/right_side", center: [5.194, 4.984], size: [0.02, 0.4], yaw: 0}
  - {type: box, label: "cabinet:…/cabinet_back_plate", center: [-5.237, -1.576], size: [0.02, 0.45], yaw: 0}
  - {type: box, label: "cabinet:…/cabinet_left_plate", center: [-5.472, -1.341], size: [0.45, 0.02], yaw: 0}
  - {type: box, label: "cabinet:…/cabinet_right_plate", center: [-5.472, -1.811], size: [0.45, 0.02], yaw: 0}
  - {type: box, label: "cabinet_0:…/cabinet_back_plate", center: [-5.238, -2.065], size: [0.02, 0.45], yaw: 0}
  - {type: box, label: "cabinet_0:…/cabinet_left_plate", center: [-5.473, -1.83], size: [0.45, 0.02], yaw: 0}
  - {type: box, label: "cabinet_0:…/cabinet_right_plate", center: [-5.473, -2.3], size: [0.45, 0.02], yaw: 0}
  - {type: box, label: "cabinet_1:…/cabinet_back_plate", center: [-7.184, 1.013], size: [0.02, 0.45], yaw: -1.5708}
  - {type: box, label: "cabinet_1:…/cabinet_left_plate", center: [-6.949, 1.248], size: [0.45, 0.02], yaw: -1.5708}
  - {type: box, label: "cabinet_1:…/cabinet_right_plate", center: [-7.419, 1.248], size: [0.45, 0.02], yaw: -1.5708}
  - {type: box, label: "cafe_table:link/column", center: [6.359, -3.192], size: [0.042, 0.042], yaw: 0}
  - {type: box, label: "cafe_table_0:link/column", center: [6.359, -2.278], size: [0.042, 0.042], yaw: 0}
  - {type: circle, label: "table:link/front_left_leg", center: [-1.977, 2.804], radius: 0.02}
  - {type: circle, label: "table:link/front_right_leg", center: [-1.977, 2.044], radius: 0.02}
  - {type: circle, label: "table:link/back_right_leg", center: [-3.337, 2.044], radius: 0.02}
  - {type: circle, label: "table:link/back_left_leg", center: [-3.337, 2.804], radius: 0.02}
  # Mesh-only furniture (dimensions unverified): footprints guessed from the Gazebo models' look.
  - {type: box, label: "Mailbox (mesh; approximated)", center: [0.8835, -0.5762], size: [0.45, 0.3], yaw: 3.1416, approximate: true}
  - {type: circle, label: "first_2015_trash_can (mesh; approximated)", center: [1.8835, 1.9119], radius: 0.2, approximate: true}
  - {type: circle, label: "first_2015_trash_can_0 (mesh; approximated)", center: [-4.6935, 4.8944], radius: 0.2, approximate: true}
  # table_marble sits at z 0.648 on a pedestal: its base is modelled as one post.
  - {type: circle, label: "table_marble pedestal (mesh; approximated)", center: [4.8835, 2.9258], radius: 0.12, approximate: true}
