format: jb-book
root: intro
parts:
  - caption: "Part I: From complex rotors to the quaternion sandwich"
    numbered: true
    chapters:
      - file: chapters/01_plane
  - caption: "Appendices"
    chapters:
      - file: chapters/api
