format: jb-book
root: intro
parts:
  - caption: "Part I: From complex rotors to the quaternion sandwich"
    numbered: true
    chapters:
      - file: chapters/01_plane
      - file: chapters/02_space
      - file: chapters/03_algebra
      - file: chapters/04_sides
      - file: chapters/05_sandwich
  - caption: "Part II: Quaternions in practice"
    numbered: true
    chapters:
      - file: chapters/06_matrix
      - file: chapters/07_conversions
      - file: chapters/08_interpolation
      - file: chapters/09_kinematics
      - file: chapters/10_choosing
  - caption: "Appendices"
    chapters:
      - file: chapters/api
