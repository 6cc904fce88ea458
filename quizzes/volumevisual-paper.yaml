# yaml-language-server: $schema=./quiz.schema.json
#
# The 21 quiz questions of the VolumeVisual paper (Appendix A.2), as a ready quiz. Choice answers, grader notes,
# reference parameters and rubrics are ours. Where the paper's data set is not available to us (Atmospheric, UNC
# Brain, Five Jets, Hurricane Isabel, Combustion HR), the question is adapted to a data set we ship, and both the
# question text and its authorNote say so. Data set ids are those of datasets/ (the shipped catalogue).
#
# Conventions (packages/quiz-schema): transfer function values are normalized over the data set's range (0 = min,
# 1 = max); the isovalue is in data units; opacity is per reference step (half a voxel). Every question is worth
# 100 points, as the paper graded them (section 5.5).
schemaVersion: 1
id: volumevisual-paper
title: "VolumeVisual quiz: direct volume rendering and isosurfaces"
description: |
  Twenty-one questions from the VolumeVisual study (paper Appendix A.2): nine about volume visualization in
  general and twelve about data sets, seven of which ask you to set rendering parameters. Every change you make is
  saved automatically; you can leave and come back on any device until you submit.
settings:
  attemptsAllowed: 2
  timeLimitMinutes: null
  dueAt: null
  shuffleQuestions: false
  shuffleOptions: false
  revealAnswersAfterRelease: true

questions:
  - id: q1
    title: Q1
    kind: text
    points: 100
    prompt: Comparing direct volume rendering and isosurface rendering, point out their respective pros and cons.
    graderNotes: |
      Full credit names at least two points on each side.
      DVR pros: shows the whole scalar field at once, including semi-transparent, fuzzy and amorphous features;
      no intermediate geometry; the transfer function can highlight several value ranges together. DVR cons:
      expensive per frame (many samples per pixel, every frame); a good transfer function is hard to find;
      overlapping translucent structures can be hard to read; depth and exact boundaries are ambiguous.
      IR pros: a crisp, opaque surface with clear shading and depth cues; fast to render once extracted (triangles
      on the GPU); the surface can be measured, exported, printed. IR cons: shows only one value at a time; must be
      re-extracted (marching cubes) when the isovalue changes; loses everything off the surface; noisy data gives
      spurious small surfaces; binary decision per voxel (no notion of uncertainty).
    explanation: |
      DVR maps every sample to color and opacity and composites them along rays, so it shows the whole field but
      costs work on every frame and depends on a good transfer function. Isosurface rendering extracts one surface
      (marching cubes) that renders fast and crisply but shows a single value and hides everything else.

  - id: q2
    title: Q2
    kind: single-choice
    points: 100
    prompt: |
      Assume the resolution of a volume is 128 in each dimension. The sampling distance is one voxel wide during the
      raycasting process. How many samples at most are taken along one ray?
    options:
      - { id: a, text: "128" }
      - { id: b, text: "About 181 (128 × √2)" }
      - { id: c, text: "About 222 (128 × √3)" }
      - { id: d, text: "384 (3 × 128)" }
      - { id: e, text: "16,384 (128 × 128)" }
    correct: c
    explanation: |
      The longest path through a cube is its space diagonal, 128 × √3 ≈ 221.7 voxels long, so a ray along it takes
      about 222 samples one voxel apart (221 or 222 depending on whether both ends are sampled). Rays parallel to
      an axis take only 128.

  - id: q3
    title: Q3
    kind: multiple-choice
    points: 100
    partialCredit: right-minus-wrong
    prompt: Which operations will likely increase the computation cost of direct volume rendering? Select all that apply.
    options:
      - { id: sampling, text: "Increasing the sampling rate (more samples along each ray)" }
      - { id: image-size, text: "Rendering a larger image (more pixels, so more rays)" }
      - { id: lighting, text: "Turning lighting on (a gradient and a shading computation at every sample)" }
      - { id: opaque-tf, text: "Making the transfer function more opaque, so that rays saturate sooner" }
      - { id: cutting, text: "Using the cutting planes to remove most of the volume" }
      - { id: colors, text: "Changing the colors of the transfer function" }
    correct: [sampling, image-size, lighting]
    explanation: |
      Cost grows with the number of rays (pixels), the samples per ray (sampling rate) and the work per sample
      (lighting needs a gradient, i.e. six more texture lookups with central differences, plus shading). A more
      opaque transfer function lets early ray termination stop rays sooner, and cutting planes shorten rays: both
      reduce the cost. Colors do not change the amount of work.

  - id: q4
    title: Q4
    kind: text
    points: 100
    prompt: |
      Turn on the axes (red, green and blue are the data's X, Y and Z axes). This tornado is a wind field: the
      volume holds the squared wind speed, and the tornado's vertical axis is one of the data's three axes. Which
      axis is the tornado's vertical axis, and toward which end of it (+ or −) does the funnel widen? Explain what
      in the rendering tells you.

      (Adapted from the paper's Q4, which used an atmospheric wind data set that we do not have and asked which
      wind directions it shows. A squared speed cannot show a direction, so this version asks about orientation.)
    authorNote: |
      Stand-in: the paper's "Atmospheric" data set is not available. We use our Tornado (regenerated from Crawfis'
      public generator; the file's X axis is the generator's height axis). The original question asked for two wind
      directions; a scalar speed field cannot show direction, so the question keeps the skill it tested (reading
      orientation from the axes) and changes what is asked.
    scene:
      dataset: { id: tornado }
      panel: switch
      initial:
        schemaVersion: 1
        dataset: { id: tornado }
        transferFunction:
          colorNodes:
            [
              { value: 0, color: "#2f2f2f" },
              { value: 0.221, color: "#5ab8ff" },
              { value: 0.465, color: "#fff033" },
              { value: 0.738, color: "#ff2902" },
              { value: 1, color: "#ffffff" },
            ]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.174, opacity: 0 },
              { value: 0.299, opacity: 0.096 },
              { value: 0.428, opacity: 0.136 },
              { value: 0.578, opacity: 0.229 },
              { value: 0.699, opacity: 0.363 },
              { value: 0.803, opacity: 0.58 },
              { value: 0.811, opacity: 0.05 },
              { value: 1, opacity: 0.05 },
            ]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view: { rotation: [0.15, 0.25, 0, 0.9566], translateX: 0, translateY: 0, scale: 1, projection: perspective }
        isovalue: 0.01474
        axes: false
        background: "#ffffff"
    graderNotes: |
      The vertical (rotation) axis is X (red). The funnel is narrowest at X = 0 and widens toward +X: in the
      generator the funnel's radius grows with height, from 0.1 of the box at the bottom to about 0.6 at the top,
      and the calm ring around the fast core (radius r + r2) grows from 0.3 to 0.9 of the box. Full credit: X, widening
      toward +X, and a reason (the cross-sections perpendicular to X are circles/rings that grow along X; turning
      the volume so that X points up shows an upright funnel). 50 points for the right axis with a wrong or
      missing direction; 25 for a sound explanation of a wrong axis.

  - id: q5
    title: Q5
    kind: multiple-choice
    points: 100
    partialCredit: right-minus-wrong
    prompt: Which techniques are the most often used for optimizing the efficiency of direct volume rendering? Select all that apply.
    options:
      - { id: early-termination, text: "Early ray termination" }
      - { id: empty-space, text: "Empty space skipping" }
      - { id: adaptive, text: "Adaptive sampling (fewer samples where the data changes slowly)" }
      - { id: marching-cubes, text: "Marching cubes" }
      - { id: more-samples, text: "A higher sampling rate" }
      - { id: phong, text: "Phong shading instead of Gouraud shading" }
    correct: [early-termination, empty-space, adaptive]
    explanation: |
      Early ray termination stops a ray once its accumulated opacity is (nearly) 1; empty space skipping jumps
      over regions the transfer function makes fully transparent (often with an octree or a min/max grid); and
      adaptive sampling spends samples where they matter. Marching cubes extracts isosurfaces; a higher sampling
      rate and per-pixel shading add work instead of removing it.

  - id: q6
    title: Q6
    kind: parameter-task
    points: 100
    prompt: |
      The basin (the pot) of the bonsai is already shown in the rendering. Use the transfer function editor to show
      the leaves and the branches as well. The image below shows one way it can look.
    authorNote: |
      Paper data set (Bonsai, same CT scan; ours is the original 256³ uint8). The initial transfer function keeps
      only the paper tool's opacity peak on the pot (0.71-0.85); the reference adds the paper's own peaks for the
      leaves (0.14-0.26) and the branches (0.37-0.51). Values checked on our volume: above the pot (y > 0.3),
      0.15-0.3 are the leaves, 0.3-0.55 the trunk and branches; values above 0.6 occur only in the pot (y < 0.29).
      The reference image is shown, since part of the grade compares the student's rendering with it.
    referenceImage: dvr
    scene:
      dataset: { id: bonsai }
      panel: dvr
      controls: { transferFunction: true }
      initial:
        schemaVersion: 1
        dataset: { id: bonsai }
        transferFunction:
          colorNodes:
            [
              { value: 0, color: "#33a8ff" },
              { value: 0.184, color: "#44bb44" },
              { value: 0.443, color: "#e28800" },
              { value: 0.723, color: "#ff2902" },
              { value: 1, color: "#dbdbdb" },
            ]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.69, opacity: 0 },
              { value: 0.71, opacity: 0.314 },
              { value: 0.771, opacity: 0.455 },
              { value: 0.836, opacity: 0.314 },
              { value: 0.852, opacity: 0 },
              { value: 1, opacity: 0 },
            ]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view: { rotation: [0, 0.2, 0, 0.9798], translateX: 0, translateY: 0, scale: 1, projection: perspective }
        isovalue: 116
        axes: false
        background: "#ffffff"
    reference:
      schemaVersion: 1
      dataset: { id: bonsai }
      transferFunction:
        colorNodes:
          [
            { value: 0, color: "#33a8ff" },
            { value: 0.184, color: "#44bb44" },
            { value: 0.443, color: "#e28800" },
            { value: 0.723, color: "#ff2902" },
            { value: 1, color: "#dbdbdb" },
          ]
        opacityNodes:
          [
            { value: 0, opacity: 0 },
            { value: 0.122, opacity: 0 },
            { value: 0.138, opacity: 0.339 },
            { value: 0.201, opacity: 0.486 },
            { value: 0.26, opacity: 0.339 },
            { value: 0.271, opacity: 0 },
            { value: 0.329, opacity: 0 },
            { value: 0.374, opacity: 0.19 },
            { value: 0.438, opacity: 0.258 },
            { value: 0.507, opacity: 0.184 },
            { value: 0.55, opacity: 0 },
            { value: 0.69, opacity: 0 },
            { value: 0.71, opacity: 0.314 },
            { value: 0.771, opacity: 0.455 },
            { value: 0.836, opacity: 0.314 },
            { value: 0.852, opacity: 0 },
            { value: 1, opacity: 0 },
          ]
      samplingRate: 1
      lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
      cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
      view: { rotation: [0, 0.2, 0, 0.9798], translateX: 0, translateY: 0, scale: 1, projection: perspective }
      isovalue: 116
      axes: false
      background: "#ffffff"
    rubric:
      criteria:
        - id: leaves
          kind: tf-opacity
          label: "The leaves are shown"
          points: 25
          from: 0.16
          to: 0.24
          statistic: max
          min: 0.15
        - id: branches
          kind: tf-opacity
          label: "The branches are shown"
          points: 25
          from: 0.38
          to: 0.5
          statistic: max
          min: 0.12
        - id: basin
          kind: tf-opacity
          label: "The basin is still shown"
          points: 5
          from: 0.72
          to: 0.84
          statistic: max
          min: 0.12
        - id: image
          kind: image-ssim
          label: "The rendering resembles the reference"
          points: 45
          mode: dvr
          fullCreditAt: 0.75
          zeroCreditAt: 0.45
    explanation: |
      In the bonsai CT, leaves have low densities (about 0.14-0.26 of the range), the trunk and branches are denser
      (about 0.37-0.51), and the pot is densest. Each needs its own opacity peak; a peak also on the lowest values
      would fill the view with noise.

  - id: q7
    title: Q7
    kind: single-choice
    points: 100
    prompt: Which process is not included in direct volume rendering?
    options:
      - { id: sampling, text: "Sampling the volume along each viewing ray" }
      - { id: interpolation, text: "Interpolating scalar values between voxels" }
      - id: classification
        text: "Classification: mapping values to colors and opacities with a transfer function"
      - { id: compositing, text: "Compositing the samples front to back" }
      - { id: extraction, text: "Isosurface extraction" }
    correct: extraction
    explanation: |
      Isosurface extraction (e.g. marching cubes) produces triangles for isosurface rendering, before it is drawn.
      Direct volume rendering works on the samples directly: sample, interpolate, classify, shade and composite.

  - id: q8
    title: Q8
    kind: parameter-task
    points: 100
    prompt: |
      The rendering of this head MRI is upside down and too small. Adjust the viewing parameters to correct these
      (the top of the head should point up and the head should fill most of the panel). Then use the color picker
      to choose natural colors for the skin and for the brain.

      (The paper used the UNC Brain MRI, which we do not have; this is a clinical MRI of a head from the SCI
      Institute's Seg3D data.)
    authorNote: |
      Stand-in: the paper's "UNC Brain" is not available. mri-head is a T1 MRI of a head (160 x 232 x 160, SCI
      Institute Seg3D data, MIT license). The top of the head is the volume's +Z (its NIfTI sform is the identity,
      and the head's cross-section shrinks toward +Z: 21,829 tissue voxels in the first slice, 154 in the last).
      Skin and brain values were measured on the volume: the outermost tissue along rays from the center has a
      median normalized value of 0.38; tissue near the center of the head (brain), 0.47. The initial view turns the
      head upside down (rotation of 90 degrees about X) at scale 0.45; the reference shows it upright, face to the
      viewer, at scale 1.
    referenceImage: none
    scene:
      dataset: { id: mri-head }
      panel: dvr
      controls: { transferFunction: true }
      initial:
        schemaVersion: 1
        dataset: { id: mri-head }
        transferFunction:
          colorNodes: [{ value: 0, color: "#000000" }, { value: 1, color: "#ffffff" }]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.12, opacity: 0 },
              { value: 0.3, opacity: 0.08 },
              { value: 1, opacity: 0.4 },
            ]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view: { rotation: [0.7071, 0, 0, 0.7071], translateX: 0, translateY: 0, scale: 0.45, projection: perspective }
        isovalue: 190
        axes: false
        background: "#ffffff"
    reference:
      schemaVersion: 1
      dataset: { id: mri-head }
      transferFunction:
        colorNodes:
          [
            { value: 0, color: "#000000" },
            { value: 0.3, color: "#b07850" },
            { value: 0.38, color: "#e0ac8a" },
            { value: 0.47, color: "#d9a5a5" },
            { value: 0.6, color: "#f2e6e6" },
            { value: 1, color: "#ffffff" },
          ]
        opacityNodes:
          [
            { value: 0, opacity: 0 },
            { value: 0.12, opacity: 0 },
            { value: 0.3, opacity: 0.08 },
            { value: 1, opacity: 0.4 },
          ]
      samplingRate: 1
      lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
      cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
      view: { rotation: [0, 0.7071, 0.7071, 0], translateX: 0, translateY: 0, scale: 1, projection: perspective }
      isovalue: 190
      axes: false
      background: "#ffffff"
    rubric:
      criteria:
        - id: upright
          kind: view-direction
          label: "The head is upright (its top points up)"
          points: 30
          volumeAxis: "+z"
          screen: up
          maxAngleDeg: 30
        - id: size
          kind: view-range
          label: "The head fills most of the panel"
          points: 20
          measure: scale
          min: 0.8
          max: 1.8
        - id: skin
          kind: tf-color
          label: "A natural skin color"
          points: 20
          value: 0.38
          target: "#e0ac8a"
          fullCreditDeltaE: 15
          zeroCreditDeltaE: 35
        - id: brain
          kind: tf-color
          label: "A natural brain color"
          points: 20
          value: 0.47
          target: "#d9a5a5"
          fullCreditDeltaE: 15
          zeroCreditDeltaE: 35
        - id: natural
          kind: manual
          label: "The colors look natural overall"
          points: 10
          guidance: "Skin in a skin tone, brain pinkish gray, no rainbow or neon colors on the head."
    explanation: |
      Rotating 180 degrees about the screen's horizontal axis turns the head upright, and a scale near 1 fits it to
      the panel. The color picker edits the transfer function's color at the values of skin and brain tissue.

  - id: q9
    title: Q9
    kind: multiple-choice
    points: 100
    partialCredit: right-minus-wrong
    prompt: Which options will influence the final accumulated opacity of direct volume rendering? Select all that apply.
    options:
      - { id: tf-opacity, text: "The opacities in the transfer function" }
      - { id: path, text: "How much of the volume the ray passes through (e.g. after the cutting planes)" }
      - { id: values, text: "The scalar values along the ray" }
      - { id: ambient-diffuse, text: "The ambient and diffuse lighting coefficients" }
      - { id: tf-colors, text: "The colors in the transfer function" }
      - { id: specular, text: "The specular coefficient and the shininess" }
    correct: [tf-opacity, path, values]
    explanation: |
      The accumulated opacity A = 1 - Π(1 - αᵢ) depends only on the opacities αᵢ of the samples on the ray, that
      is on the transfer function's opacities, the values the ray meets, and how far it travels through the kept
      volume. Lighting changes the color of each sample, never its opacity, and so do the transfer function's colors.

  - id: q10
    title: Q10
    kind: parameter-task
    points: 100
    prompt: |
      Adjust the lighting parameters and the sampling rate to generate a rendering similar to the image below.

      (The paper used its Five Jets data set, which we do not have; this is a simulation of fuel injected into a
      combustion chamber.)
    authorNote: |
      Stand-in: the paper's "Five Jets" is not available; we use Fuel (64³, a jet of fuel injected into a
      combustion chamber; volvis.org). It keeps the question's point (lighting and sampling rate change the image
      while the transfer function stays) and renders fast for the grader. Only the lighting and sampling rate
      controls are enabled, so the reference image can be matched exactly.
    referenceImage: dvr
    scene:
      dataset: { id: fuel }
      panel: dvr
      controls:
        {
          transferFunction: false,
          cutting: false,
          viewing: false,
          isovalue: false,
          lighting: true,
          samplingRate: true,
          axes: true,
        }
      initial:
        schemaVersion: 1
        dataset: { id: fuel }
        transferFunction: &fuel-tf
          colorNodes:
            [
              { value: 0, color: "#dbdbdb" },
              { value: 0.139, color: "#5cc45c" },
              { value: 0.268, color: "#c019ea" },
              { value: 0.633, color: "#44c1ff" },
              { value: 0.775, color: "#ff2902" },
              { value: 1, color: "#ffffff" },
            ]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.05, opacity: 0 },
              { value: 0.1, opacity: 0.3 },
              { value: 0.3, opacity: 0.5 },
              { value: 0.6, opacity: 0.6 },
              { value: 1, opacity: 0.7 },
            ]
        samplingRate: 0.3
        lighting: { enabled: false, ambient: 0.6, diffuse: 0.3, specular: 0, shininess: 8, contrast: 0 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view:
          &fuel-view {
            rotation: [0.2, 0.3, 0.05, 0.9311],
            translateX: 0,
            translateY: 0,
            scale: 1.2,
            projection: perspective,
          }
        isovalue: 60
        axes: false
        background: "#ffffff"
    reference:
      schemaVersion: 1
      dataset: { id: fuel }
      transferFunction: *fuel-tf
      samplingRate: 3
      lighting: { enabled: true, ambient: 0.2, diffuse: 0.9, specular: 0.7, shininess: 48, contrast: 0.2 }
      cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
      view: *fuel-view
      isovalue: 60
      axes: false
      background: "#ffffff"
    rubric:
      criteria:
        - { id: lighting, kind: lighting-on, label: "Lighting is on", points: 20 }
        - id: sampling
          kind: parameter-range
          label: "A sampling rate like the reference's"
          points: 20
          parameter: samplingRate
          min: 2
        - id: ambient
          kind: parameter-range
          label: "Little ambient light, like the reference"
          points: 10
          parameter: lighting.ambient
          min: 0.05
          max: 0.35
        - id: diffuse
          kind: parameter-range
          label: "Strong diffuse light, like the reference"
          points: 10
          parameter: lighting.diffuse
          min: 0.7
          max: 1
        - id: specular
          kind: parameter-range
          label: "Clear specular highlights, like the reference"
          points: 10
          parameter: lighting.specular
          min: 0.45
          max: 0.95
        - id: shininess
          kind: parameter-range
          label: "Highlights about as sharp as the reference's"
          points: 10
          parameter: lighting.shininess
          min: 24
          max: 96
        - id: image
          kind: image-ssim
          label: "The rendering resembles the reference"
          points: 20
          mode: dvr
          fullCreditAt: 0.97
          zeroCreditAt: 0.85
    explanation: |
      The reference uses lighting with little ambient, strong diffuse and clear specular light, and three samples
      per reference step, which removes the banding of the coarse initial sampling.

  - id: q11
    title: Q11
    kind: text
    points: 100
    prompt: |
      Given the two direct volume rendering images of the lobster data set below, why does the right image have
      a better visual quality? Explain briefly.
    authorNote: |
      Paper data set (Lobster; ours is a lossy preview of the same scan). The two figures differ only in the
      sampling rate: 0.25 (left) and 4 (right) samples per reference step.
    scene:
      dataset: { id: lobster }
      panel: dvr
      initial: &lobster-right
        schemaVersion: 1
        dataset: { id: lobster }
        transferFunction: &lobster-tf
          colorNodes:
            [{ value: 0, color: "#dbdbdb" }, { value: 0.56, color: "#ff2902" }, { value: 1, color: "#ffffff" }]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.45, opacity: 0 },
              { value: 0.53, opacity: 0.4 },
              { value: 0.6, opacity: 0.5 },
              { value: 0.66, opacity: 0 },
              { value: 1, opacity: 0 },
            ]
        samplingRate: 4
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view:
          &lobster-view {
            rotation: [0.33, 0.12, 0.19, 0.9164],
            translateX: 0,
            translateY: 0,
            scale: 1.1,
            projection: perspective,
          }
        isovalue: 140
        axes: false
        background: "#ffffff"
    figures:
      - id: left
        caption: Left
        mode: dvr
        params:
          schemaVersion: 1
          dataset: { id: lobster }
          transferFunction: *lobster-tf
          samplingRate: 0.25
          lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
          cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
          view: *lobster-view
          isovalue: 140
          axes: false
          background: "#ffffff"
      - id: right
        caption: Right
        mode: dvr
        params: *lobster-right
    graderNotes: |
      The right image is rendered with a much higher sampling rate (4 samples per reference step against 0.25 on
      the left, i.e. 16 times as many samples per ray). With too few samples, rays step over thin parts of the
      shell and the samples of neighboring rays fall on the same planes, which shows as wood-grain or ring
      (slicing) artifacts and jagged edges; more samples reconstruct the volume faithfully and the shading is
      smooth. Opacity is corrected for the step size (paper Eq. 1), so the overall brightness is the same.
      Full credit: sampling rate (or number of samples / step size) plus the artifacts it causes. 60 points for
      "more samples" without saying what goes wrong with few. Lighting or transfer function answers get no credit
      (both are the same in the two images).
    explanation: |
      The right image takes 16 times as many samples per ray. Too few samples skip thin structures and cause
      wood-grain (slicing) artifacts; opacity correction keeps the brightness the same.

  - id: q12
    title: Q12
    kind: parameter-task
    points: 100
    prompt: |
      The image below is an isosurface rendering of this combustion data set. Adjust the transfer function so that
      the direct volume rendering shows the same surface, in a similar color, and little else. Use the DVR/IR
      switch to compare.
    authorNote: |
      Data set: combustion-oh, a J. Chen HCCI combustion DNS field of OH, a stand-in of the same kind as the
      paper's "Combustion (OH)" (not the same simulation). The reference isosurface is at OH = 5.8 (normalized
      0.527, inside the field's main band of structures at 0.50-0.60; the background sits near 0.075). The
      reference's transfer function has a single opacity peak at that value, colored as the isosurface.
    referenceImage: ir
    scene:
      dataset: { id: combustion-oh }
      panel: switch
      controls: { transferFunction: true }
      initial:
        schemaVersion: 1
        dataset: { id: combustion-oh }
        transferFunction:
          colorNodes: [{ value: 0, color: "#3b4cc0" }, { value: 0.5, color: "#dddddd" }, { value: 1, color: "#b40426" }]
          opacityNodes: [{ value: 0, opacity: 0 }, { value: 0.2, opacity: 0 }, { value: 1, opacity: 0.3 }]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view:
          &oh-view {
            rotation: [0.25, -0.3, 0, 0.9204],
            translateX: 0,
            translateY: 0,
            scale: 1,
            projection: perspective,
          }
        isovalue: 5.8
        axes: false
        background: "#ffffff"
    reference:
      schemaVersion: 1
      dataset: { id: combustion-oh }
      transferFunction:
        colorNodes:
          [
            { value: 0, color: "#dbdbdb" },
            { value: 0.316, color: "#33a8ff" },
            { value: 0.447, color: "#44bb44" },
            { value: 0.527, color: "#ffee11" },
            { value: 0.609, color: "#ffee11" },
            { value: 0.801, color: "#ff2902" },
            { value: 1, color: "#ffffff" },
          ]
        opacityNodes:
          [
            { value: 0, opacity: 0 },
            { value: 0.49, opacity: 0 },
            { value: 0.527, opacity: 0.6 },
            { value: 0.565, opacity: 0 },
            { value: 1, opacity: 0 },
          ]
      samplingRate: 1
      lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
      cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
      view: *oh-view
      isovalue: 5.8
      axes: false
      background: "#ffffff"
    rubric:
      criteria:
        - id: peak
          kind: tf-opacity
          label: "The isosurface's value is opaque"
          points: 25
          from: 0.51
          to: 0.545
          statistic: max
          min: 0.3
        - id: above
          kind: tf-opacity
          label: "Higher values are transparent"
          points: 15
          from: 0.62
          to: 1
          statistic: max
          max: 0.1
        - id: color
          kind: tf-color
          label: "The surface's color matches the isosurface"
          points: 20
          value: 0.527
          target: "#ffee11"
          fullCreditDeltaE: 12
          zeroCreditDeltaE: 35
        - id: image
          kind: image-ssim
          label: "The rendering resembles the reference"
          points: 40
          mode: dvr
          fullCreditAt: 0.85
          zeroCreditAt: 0.5
    explanation: |
      An isosurface shows one value. DVR shows the same surface when the transfer function has a narrow, opaque
      peak at that value and is transparent elsewhere; in VolumeVisual the isosurface takes its color from the
      transfer function at its normalized value, so the same color node colors both.

  - id: q13
    title: Q13
    kind: single-choice
    points: 100
    prompt: Which technique is most often used for isosurface extraction?
    options:
      - { id: raycasting, text: "Ray casting" }
      - { id: marching-cubes, text: "Marching cubes" }
      - { id: slicing, text: "Texture-based slicing" }
      - { id: splatting, text: "Splatting" }
      - { id: shear-warp, text: "Shear-warp factorization" }
    correct: marching-cubes
    explanation: |
      Marching cubes (Lorensen and Cline, 1987) visits each cell, classifies its eight corners against the isovalue
      and emits triangles from a table of cases. The others are direct volume rendering methods.

  - id: q14
    title: Q14
    kind: parameter-task
    points: 100
    prompt: |
      Adjust the lighting parameters and use the cutting planes to show a thin slab through the middle of this
      volume, similar to the image below.

      (The paper showed a slab of the Hurricane Isabel water vapor, which we do not have; this is the density of a
      simulated Rayleigh-Taylor mixing layer, Miranda.)
    authorNote: |
      Stand-in: "Hurricane Isabel (VAPOR)" is not available. Miranda (LLNL, density of a Rayleigh-Taylor
      instability, 128³ preview) has cloud-like structures like the vapor field. The reference keeps the slab
      0.42 <= x <= 0.58 and looks along X; only the cutting and lighting controls are enabled.
    referenceImage: dvr
    scene:
      dataset: { id: miranda }
      panel: dvr
      controls:
        {
          transferFunction: false,
          cutting: true,
          lighting: true,
          viewing: false,
          samplingRate: false,
          isovalue: false,
          axes: true,
        }
      initial:
        schemaVersion: 1
        dataset: { id: miranda }
        transferFunction: &miranda-tf
          colorNodes: [{ value: 0, color: "#3b4cc0" }, { value: 0.5, color: "#dddddd" }, { value: 1, color: "#b40426" }]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.1, opacity: 0.05 },
              { value: 0.5, opacity: 0.15 },
              { value: 0.9, opacity: 0.35 },
              { value: 1, opacity: 0.35 },
            ]
        samplingRate: 1
        lighting: { enabled: false, ambient: 0.5, diffuse: 0.5, specular: 0, shininess: 16, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view:
          &miranda-view {
            rotation: [-0.5, -0.5, -0.5, 0.5],
            translateX: 0,
            translateY: 0,
            scale: 1,
            projection: perspective,
          }
        isovalue: 2
        axes: false
        background: "#ffffff"
    reference:
      schemaVersion: 1
      dataset: { id: miranda }
      transferFunction: *miranda-tf
      samplingRate: 1
      lighting: { enabled: true, ambient: 0.15, diffuse: 0.85, specular: 0.5, shininess: 32, contrast: 0.3 }
      cutting: { x: [0.42, 0.58], y: [0, 1], z: [0, 1] }
      view: *miranda-view
      isovalue: 2
      axes: false
      background: "#ffffff"
    rubric:
      criteria:
        - id: slab
          kind: cutting-box
          label: "A thin slab through the middle, across X"
          points: 30
          mode: enclose
          box: { x: [0.47, 0.53], y: [0.05, 0.95], z: [0.05, 0.95] }
          maxKeptFraction: 0.22
        - { id: lighting, kind: lighting-on, label: "Lighting is on", points: 10 }
        - id: diffuse
          kind: parameter-range
          label: "Strong diffuse light"
          points: 10
          parameter: lighting.diffuse
          min: 0.6
        - id: specular
          kind: parameter-range
          label: "Moderate specular highlights"
          points: 10
          parameter: lighting.specular
          min: 0.25
          max: 0.8
        - id: ambient
          kind: parameter-range
          label: "Little ambient light"
          points: 10
          parameter: lighting.ambient
          max: 0.35
        - id: image
          kind: image-ssim
          label: "The rendering resembles the reference"
          points: 30
          mode: dvr
          fullCreditAt: 0.85
          zeroCreditAt: 0.5
    explanation: |
      Moving both X cutting planes toward the middle keeps a slab; shading with strong diffuse light brings out
      the mixing structures on its faces.

  - id: q15
    title: Q15
    kind: text
    points: 100
    prompt: |
      Given the two direct volume rendering images of the foot below, which one has a better transfer function
      applied? State at least two reasons.
    authorNote: |
      Paper data set (Foot; ours is a different CT scan of a foot). Image A: translucent skin (opacity 0.03 at
      0.15-0.25) and opaque white bone (from 0.32); Image B: a rainbow color map and opacity 0.5 from 0.1 up, so
      the skin is opaque.
    scene:
      dataset: { id: foot }
      panel: dvr
      initial: &foot-a
        schemaVersion: 1
        dataset: { id: foot }
        transferFunction:
          colorNodes:
            [
              { value: 0, color: "#000000" },
              { value: 0.15, color: "#ffc56d" },
              { value: 0.35, color: "#f0f0f0" },
              { value: 1, color: "#ffffff" },
            ]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.08, opacity: 0 },
              { value: 0.15, opacity: 0.03 },
              { value: 0.25, opacity: 0.03 },
              { value: 0.32, opacity: 0.6 },
              { value: 1, opacity: 0.8 },
            ]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view:
          &foot-view {
            rotation: [0, 0.3827, 0, 0.9239],
            translateX: 0,
            translateY: 0,
            scale: 1,
            projection: perspective,
          }
        isovalue: 90
        axes: false
        background: "#ffffff"
    figures:
      - id: a
        caption: Image A
        mode: dvr
        params: *foot-a
      - id: b
        caption: Image B
        mode: dvr
        params:
          schemaVersion: 1
          dataset: { id: foot }
          transferFunction:
            colorNodes:
              [{ value: 0, color: "#ff0000" }, { value: 0.5, color: "#00ff00" }, { value: 1, color: "#0000ff" }]
            opacityNodes:
              [
                { value: 0, opacity: 0 },
                { value: 0.05, opacity: 0 },
                { value: 0.1, opacity: 0.5 },
                { value: 1, opacity: 0.5 },
              ]
          samplingRate: 1
          lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
          cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
          view: *foot-view
          isovalue: 90
          axes: false
          background: "#ffffff"
    graderNotes: |
      Image A is better. Reasons (two needed for full credit, 50 points each): (1) soft tissue is nearly
      transparent, so the bones inside are visible instead of hidden behind opaque skin; (2) air and background
      values are fully transparent; (3) the bones stand out with a high, distinct opacity: the transfer function
      separates the materials; (4) the colors mean something (skin tone for soft tissue, white for bone) where B
      uses an arbitrary rainbow that suggests boundaries that are not in the data; (5) B's equal opacity for
      everything above 0.1 shows only the outer surface. Choosing B earns nothing; reasons that are true of A
      but irrelevant (e.g. "it is brighter") earn no credit.

  - id: q16
    title: Q16
    kind: multiple-choice
    points: 100
    partialCredit: right-minus-wrong
    prompt: |
      Which information could NOT be read from a direct volume rendering of this tornado data set (the squared
      wind speed)? Select all that apply.
    scene:
      dataset: { id: tornado }
      panel: dvr
      initial:
        schemaVersion: 1
        dataset: { id: tornado }
        transferFunction:
          colorNodes:
            [
              { value: 0, color: "#2f2f2f" },
              { value: 0.221, color: "#5ab8ff" },
              { value: 0.465, color: "#fff033" },
              { value: 0.738, color: "#ff2902" },
              { value: 1, color: "#ffffff" },
            ]
          opacityNodes:
            [
              { value: 0, opacity: 0 },
              { value: 0.174, opacity: 0 },
              { value: 0.299, opacity: 0.096 },
              { value: 0.428, opacity: 0.136 },
              { value: 0.578, opacity: 0.229 },
              { value: 0.699, opacity: 0.363 },
              { value: 0.803, opacity: 0.58 },
              { value: 0.811, opacity: 0.05 },
              { value: 1, opacity: 0.05 },
            ]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view: { rotation: [0, 0, 0.7071, 0.7071], translateX: 0, translateY: 0, scale: 1, projection: perspective }
        isovalue: 0.01474
        axes: false
        background: "#ffffff"
    options:
      - { id: fastest, text: "Where the wind is fastest" }
      - { id: shape, text: "The shape and size of the funnel" }
      - { id: direction, text: "The direction in which the wind blows at a point" }
      - { id: rotation, text: "Whether the tornado turns clockwise or counterclockwise" }
      - { id: critical-type, text: "The type of a critical point of the flow (source, sink, saddle or center)" }
      - { id: height, text: "How the wind speed changes with height" }
    correct: [direction, rotation, critical-type]
    explanation: |
      DVR renders a scalar field, here the squared speed: where it is large or small, and the shapes those regions
      form. Direction, sense of rotation and the kind of a critical point are properties of the velocity vectors,
      which the speed alone does not contain (the paper found most students missed this).

  - id: q17
    title: Q17
    kind: text
    points: 100
    prompt: |
      Comparing the raycasting method and the texture-based slicing method for direct volume rendering, point out
      their respective pros and cons.
    graderNotes: |
      Full credit names at least two points on each side.
      Raycasting pros: per-pixel, image-order rays allow early ray termination and empty space skipping; flexible
      sampling (adaptive, any step size, jittering) and high quality; easy to add cutting, lighting, other effects
      in one shader. Raycasting cons: needs 3D textures and branching/loops in the fragment shader (historically
      slow or unavailable on GPUs); irregular memory access; cost per pixel.
      Slicing pros: object-order, draws view-aligned (or axis-aligned) textured polygons blended by the
      rasterizer, so it runs on very old or simple hardware and uses blending hardware efficiently. Slicing cons:
      no early ray termination or empty space skipping (every slice is drawn); axis-aligned slices need three
      copies of the volume and show popping and artifacts when the view changes; sampling distance varies with
      the view (needs opacity correction); quality is limited by the number of slices.

  - id: q18
    title: Q18
    kind: parameter-task
    points: 100
    prompt: |
      The image below is an isosurface rendering of the buckyball, a cage of 60 carbon atoms. Use the cutting
      planes to reveal the hollow center of the cage in the direct volume rendering, and choose a color for the
      atoms similar to the image.

      (The paper's question used the wind speed of Hurricane Isabel and asked to reveal the hurricane's eye,
      which we do not have. The buckyball's hollow center plays the eye's part here: a calm region inside a ring
      of high values.)
    authorNote: |
      Stand-in: "Hurricane Isabel (WSMAG)" is not available. Our Buckyball is synthetic: 60 Gaussians (sigma 0.07 of
      the box) on the C60 atom positions on a sphere of radius 0.42 around the center, so the center is empty (the
      field there is below 1e-7 of its maximum). The reference keeps the slab 0.38 <= z <= 0.62 and shows the ring of
      atoms around the hollow. Rubric as the paper's Q18 (section 5.5): 30 points for the cutting planes, 30 for
      the color, 40 for lighting and viewing. The isosurface is at 0.6 (normalized 0.515) and its color is the
      transfer function's there.
    referenceImage: ir
    scene:
      dataset: { id: buckyball }
      panel: switch
      controls: { transferFunction: true }
      initial:
        schemaVersion: 1
        dataset: { id: buckyball }
        transferFunction:
          colorNodes: [{ value: 0, color: "#3b4cc0" }, { value: 0.5, color: "#dddddd" }, { value: 1, color: "#b40426" }]
          opacityNodes: [{ value: 0, opacity: 0 }, { value: 0.2, opacity: 0 }, { value: 1, opacity: 0.3 }]
        samplingRate: 1
        lighting: { enabled: false, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view: { rotation: [0.2, 0.3, 0, 0.9327], translateX: 0, translateY: 0, scale: 0.5, projection: perspective }
        isovalue: 0.6
        axes: false
        background: "#ffffff"
    reference:
      schemaVersion: 1
      dataset: { id: buckyball }
      transferFunction:
        colorNodes:
          [
            { value: 0, color: "#5ab8ff" },
            { value: 0.3, color: "#5ab8ff" },
            { value: 0.515, color: "#ff8c1a" },
            { value: 0.74, color: "#ff2902" },
            { value: 1, color: "#ffffff" },
          ]
        opacityNodes:
          [
            { value: 0, opacity: 0 },
            { value: 0.4, opacity: 0 },
            { value: 0.515, opacity: 0.35 },
            { value: 0.65, opacity: 0.5 },
            { value: 1, opacity: 0.6 },
          ]
      samplingRate: 1
      lighting: { enabled: true, ambient: 0.25, diffuse: 0.8, specular: 0.6, shininess: 40, contrast: 0.2 }
      cutting: { x: [0, 1], y: [0, 1], z: [0.38, 0.62] }
      view: { rotation: [0, 0, 0, 1], translateX: 0, translateY: 0, scale: 1, projection: perspective }
      isovalue: 0.6
      axes: false
      background: "#ffffff"
    rubric:
      criteria:
        - id: cutting
          kind: cutting-box
          label: "The cutting planes open the cage and keep its hollow center"
          points: 30
          mode: enclose
          box: { x: [0.42, 0.58], y: [0.42, 0.58], z: [0.45, 0.55] }
          maxKeptFraction: 0.6
        - id: color
          kind: tf-color
          label: "The atoms' color is similar to the isosurface image"
          points: 30
          value: 0.515
          target: "#ff8c1a"
          fullCreditDeltaE: 10
          zeroCreditDeltaE: 30
        - id: lighting
          kind: lighting-on
          label: "Lighting is on and shows the gradients"
          points: 20
          minDiffuse: 0.4
        - id: distance
          kind: view-range
          label: "The volume is neither too far nor too close"
          points: 20
          measure: distance
          min: 1.25
          max: 2.9
    explanation: |
      A pair of cutting planes through the middle keeps a slab with the ring of atoms around the empty center.
      The isosurface takes its color from the transfer function at its value, so setting that color node gives the
      atoms the same color in DVR. Lighting reveals the gradients; a moderate distance keeps the whole cage in view.

  - id: q19
    title: Q19
    kind: single-choice
    points: 100
    prompt: |
      In direct volume rendering, scalar values at intermediate locations are obtained by interpolating scalar
      values at neighboring voxels. How many 3D data texture lookups does this process perform in the trilinear
      interpolation of one intermediate location?
    options:
      - { id: "1", text: "1" }
      - { id: "4", text: "4" }
      - { id: "6", text: "6" }
      - { id: "8", text: "8" }
      - { id: "27", text: "27" }
    correct: "8"
    explanation: |
      Trilinear interpolation blends the 8 voxels at the corners of the cell around the location (seven linear
      interpolations: four along x, two along y, one along z). GPU texture filtering performs those 8 reads for you
      in one filtered fetch, but the data it reads is still the 8 corners.

  - id: q20
    title: Q20
    kind: parameter-task
    points: 100
    prompt: |
      Tweak all the parameters provided in the interface to generate a direct volume rendering similar to the
      image below.

      (The paper used the heat release of a combustion simulation, which we do not have; this is a jet of heptane
      gas undergoing combustion, from the University of Utah's C-SAFE center.)
    authorNote: |
      Stand-in: "Combustion (HR)" is not available. heptane (C-SAFE, 302³; "cropped and haze removed" by its
      publisher) is a burning fuel jet, so flame colors make sense. The reference uses a black-red-orange-yellow
      flame map, opacity rising with the value, lighting on, a tilted view at scale 1.1, and 2 samples per step;
      the initial state is the renderer's defaults. Every control is enabled.
    referenceImage: dvr
    scene:
      dataset: { id: heptane }
      panel: dvr
      controls: { transferFunction: true }
      initial:
        schemaVersion: 1
        dataset: { id: heptane }
        transferFunction:
          colorNodes: [{ value: 0, color: "#3b4cc0" }, { value: 0.5, color: "#dddddd" }, { value: 1, color: "#b40426" }]
          opacityNodes: [{ value: 0, opacity: 0 }, { value: 0.2, opacity: 0 }, { value: 1, opacity: 0.3 }]
        samplingRate: 1
        lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
        cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
        view: { rotation: [0, 0, 0, 1], translateX: 0, translateY: 0, scale: 0.6, projection: perspective }
        isovalue: 128
        axes: false
        background: "#000000"
    reference:
      schemaVersion: 1
      dataset: { id: heptane }
      transferFunction:
        colorNodes:
          [
            { value: 0, color: "#000000" },
            { value: 0.1, color: "#5a0a00" },
            { value: 0.3, color: "#d9480f" },
            { value: 0.55, color: "#ff9f1c" },
            { value: 0.8, color: "#ffe066" },
            { value: 1, color: "#ffffff" },
          ]
        opacityNodes:
          [
            { value: 0, opacity: 0 },
            { value: 0.06, opacity: 0 },
            { value: 0.15, opacity: 0.04 },
            { value: 0.4, opacity: 0.15 },
            { value: 0.8, opacity: 0.4 },
            { value: 1, opacity: 0.6 },
          ]
      samplingRate: 2
      lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.3, shininess: 24, contrast: 0.3 }
      cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
      view: { rotation: [0.1, 0.2, 0, 0.9747], translateX: 0, translateY: 0, scale: 1.1, projection: perspective }
      isovalue: 128
      axes: false
      background: "#000000"
    rubric:
      criteria:
        - id: image
          kind: image-ssim
          label: "The rendering resembles the reference"
          points: 50
          mode: dvr
          fullCreditAt: 0.85
          zeroCreditAt: 0.45
        - id: flame-low
          kind: tf-color
          label: "Flame colors: orange-red for the lower values"
          points: 15
          value: 0.3
          target: "#d9480f"
          fullCreditDeltaE: 15
          zeroCreditDeltaE: 40
        - id: flame-high
          kind: tf-color
          label: "Flame colors: yellow for the higher values"
          points: 15
          value: 0.8
          target: "#ffe066"
          fullCreditDeltaE: 15
          zeroCreditDeltaE: 40
        - { id: lighting, kind: lighting-on, label: "Lighting is on", points: 20 }
    explanation: |
      The reference maps the jet's values to flame colors (dark red to yellow), makes the lowest values transparent
      and the highest the most opaque, shades with lighting, tilts the view and zooms in.

  - id: q21
    title: Q21
    kind: text
    points: 100
    prompt: |
      The two images below of the engine data set are rendered by direct volume rendering and by isosurface
      rendering, both highlighting the same scalar value. Judge which one is rendered by direct volume rendering
      and which one by isosurface rendering. Explain briefly.
    authorNote: |
      The paper does not name Q21's data set; we use Engine (CT of two cylinders of an engine block). "First" is
      the isosurface at 140 (normalized 0.55); "Second" is DVR with a narrow opacity peak at 0.55 in the same color.
      Figure ids and captions are shown to students, so they must not say which is which.
    figures:
      - id: first
        caption: First image
        mode: ir
        params: &engine-params
          schemaVersion: 1
          dataset: { id: engine }
          transferFunction:
            colorNodes:
              [{ value: 0, color: "#dbdbdb" }, { value: 0.55, color: "#e6b422" }, { value: 1, color: "#ffffff" }]
            opacityNodes:
              [
                { value: 0, opacity: 0 },
                { value: 0.5, opacity: 0 },
                { value: 0.55, opacity: 0.5 },
                { value: 0.6, opacity: 0 },
                { value: 1, opacity: 0 },
              ]
          samplingRate: 2
          lighting: { enabled: true, ambient: 0.3, diffuse: 0.7, specular: 0.4, shininess: 32, contrast: 0.2 }
          cutting: { x: [0, 1], y: [0, 1], z: [0, 1] }
          view: { rotation: [0.3, 0.2, 0, 0.9327], translateX: 0, translateY: 0, scale: 1.1, projection: perspective }
          isovalue: 140
          axes: false
          background: "#ffffff"
      - id: second
        caption: Second image
        mode: dvr
        params: *engine-params
    graderNotes: |
      The first image is the isosurface rendering, the second is direct volume rendering. Cues: the isosurface
      is a single opaque surface with crisp edges and strong, uniform shading, and nothing is seen through it;
      the DVR image is semi-transparent and soft: material around the value (not exactly at it) contributes, edges
      are fuzzy, overlapping parts show through each other, and the shading varies with the gradient. Full
      credit: both identified and one correct reason; 50 points for the right identification with a wrong or no
      reason.
