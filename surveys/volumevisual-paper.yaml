# The survey of the VolumeVisual paper (Appendix A.1, "Survey Questions"), wording as printed. Items S1-S20 are
# rated on the five-point Likert scale of its section 5.2; S21 is open text. The background question is not in the
# appendix: the paper split its participants by whether they had taken a visualization course (section 5), so it
# is asked here to make the same split. None of the paper's items is reverse-coded. Format: docs/survey.md.
schemaVersion: 1
id: volumevisual-paper
title: VolumeVisual survey
description: >-
  How well VolumeVisual helped you learn volume visualization. Rate each statement from "Strongly disagree" to
  "Strongly agree", or choose "Not applicable" if you did not use that part.
categories:
  - { id: background, label: Background, rated: false }
  - { id: user-interface, label: User interface }
  - { id: data-sets, label: Data sets }
  - { id: general, label: General }
items:
  - id: visualization-course
    label: Background
    kind: choice
    category: background
    text: Have you taken a course on visualization?
    options:
      - { id: "yes", text: "Yes" }
      - { id: "no", text: "No" }
  - id: s1
    label: S1
    kind: likert
    category: user-interface
    text: "The two side-by-side panels of direct volume rendering and isosurface rendering help me better understand the pros and cons of these two different volume visualization techniques."
  - id: s2
    label: S2
    kind: likert
    category: user-interface
    text: "The layout of the VolumeVisual interface is appropriate."
  - id: s3
    label: S3
    kind: likert
    category: user-interface
    text: "The views of direct volume rendering and isosurface rendering could be easily manipulated by mouse (touchpad) and keyboard."
  - id: s4
    label: S4
    kind: likert
    category: user-interface
    text: "The cutting plane panel is easy to use and helps me better observe the inside structure of the volume."
  - id: s5
    label: S5
    kind: likert
    category: user-interface
    text: "The lighting parameters panel is sufficient for getting desirable rendering quality of direct volume rendering and isosurface rendering."
  - id: s6
    label: S6
    kind: likert
    category: user-interface
    text: "The onboarding feature helps me better get oriented with VolumeVisual."
  - id: s7
    label: S7
    kind: likert
    category: user-interface
    text: 'The "about" page of VolumeVisual provides enough background knowledge about VolumeVisual.'
  - id: s8
    label: S8
    kind: likert
    category: user-interface
    text: "The overall interface design of VolumeVisual is intuitive and easy to follow."
  - id: s9
    label: S9
    kind: likert
    category: user-interface
    text: "For each data set, the default settings (transfer function, lighting and viewing parameters, etc.) for all the parameters are ideal."
  - id: s10
    label: S10
    kind: likert
    category: user-interface
    text: "The color picker provides enough color options to generate preferred transfer functions."
  - id: s11
    label: S11
    kind: likert
    category: user-interface
    text: "The visual effects for user interface controls help me better distinguish different controls."
  - id: s12
    label: S12
    kind: likert
    category: user-interface
    text: "The interactions are sufficient for understanding the basic volume visualization concepts."
  - id: s13
    label: S13
    kind: likert
    category: user-interface
    text: "The color picker and transfer function editor are easy to use for specifying color and opacity."
  - id: s14
    label: S14
    kind: likert
    category: user-interface
    text: "The interactions, along with the given hints, are easy to understand and follow."
  - id: s15
    label: S15
    kind: likert
    category: data-sets
    text: "The data sets provided are interesting and representative enough to help me better learn and differentiate direct volume rendering and isosurface rendering techniques."
  - id: s16
    label: S16
    kind: likert
    category: data-sets
    text: "The data sets provided are sufficient for me to learn volume visualization techniques."
  - id: s17
    label: S17
    kind: likert
    category: data-sets
    text: "The description of each data set is informative and clear."
  - id: s18
    label: S18
    kind: likert
    category: data-sets
    text: "The isovalues provided for all the data sets are sufficient and representative."
  - id: s19
    label: S19
    kind: likert
    category: general
    text: "VolumeVisual provided an enjoyable way to learn about volume visualization."
  - id: s20
    label: S20
    kind: likert
    category: general
    text: "The user interface of VolumeVisual is friendly and simple."
  - id: s21
    label: S21
    kind: text
    category: general
    text: "What one change to the items above, or other parts of VolumeVisual, would improve your learning of volume visualization?"
