format: jb-book
root: intro
parts:
  - caption: "Part I: From complex rotors to the quaternion sandwich"
    numbered: true
    chapters:
      - file: chapters/01_plane
  - caption: "Part II: Quaternions in practice"
    numbered: true
    chapters:
      - file: chapters/06_matrix
      - file: chapters/07_conversions
      - file: chapters/08_interpolation
      - file: chapters/09_kinematics
      - file: chapters/10_choosing
