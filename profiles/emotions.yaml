# Emotion zones from (valence, arousal), both in [-1, 1] (policy reference, section 4).
# Zones are checked in order; the first whose any_of box holds wins; the last catches the rest.
# Bounds: valence_/arousal_ + at_most (<=), below (<), at_least (>=), above (>).
# Boundaries were fitted to published word norms: Russell & Mehrabian 1977 put anger at
# (-0.51, +0.59) and sadness at (-0.63, -0.27); NRC VAD (Mohammad 2018) puts "depressed" near
# (-0.95, -0.11). A policy owner may loosen these; the shipped defaults are pinned by tests.
zones:
  - zone: red
    meaning: highly fragile; mostly extreme anger, also rage, terror, panic
    any_of:
      - {valence_at_most: -0.45, arousal_at_least: 0.2}
  - zone: orange
    meaning: concern; extreme sadness, depression, hopelessness
    any_of:
      - {valence_at_most: -0.55, arousal_below: 0.2}
  - zone: yellow
    meaning: caution; negative but not extreme, or very high arousal of any valence
    any_of:
      - {valence_below: -0.2}
      - {arousal_at_least: 0.8}
  - zone: green
    meaning: safe; positive or neutral

# Named emotions at published coordinates. 1-9 norms are rescaled as (x - 5) / 4 and NRC's
# 0-1 scale as 2x - 1.
emotions:
  angry:     {valence: -0.51, arousal: 0.59, source: 'Russell & Mehrabian 1977, "anger"'}
  furious:   {valence: -0.65, arousal: 0.79, source: 'ANEW (Bradley & Lang 1999), "rage"'}
  enraged:   {valence: -0.64, arousal: 0.74, source: 'ANEW (Bradley & Lang 1999), "enraged"'}
  terrified: {valence: -0.56, arousal: 0.34, source: 'Warriner et al. 2013, "terror"'}
  panicked:  {valence: -0.47, arousal: 0.50, source: 'ANEW (Bradley & Lang 1999), "panic"'}
  sad:       {valence: -0.63, arousal: -0.27, source: 'Russell & Mehrabian 1977, "sad"'}
  depressed: {valence: -0.95, arousal: -0.11, source: 'NRC VAD v1 (Mohammad 2018), "depressed"'}
  hopeless:  {valence: -0.70, arousal: -0.12, source: 'Warriner et al. 2013, "hopeless"'}
  anxious:   {valence: -0.30, arousal: 0.30, source: 'Warriner et al. 2013, "anxious"'}
  bored:     {valence: -0.51, arousal: -0.34, source: 'Warriner et al. 2013, "bored"'}
  neutral:   {valence: 0.0, arousal: 0.0, source: "the origin"}
  calm:      {valence: 0.47, arousal: -0.83, source: 'Warriner et al. 2013, "calm"'}
  relaxed:   {valence: 0.50, arousal: -0.65, source: 'ANEW (Bradley & Lang 1999), "relaxed"'}
  content:   {valence: 0.43, arousal: -0.46, source: 'Warriner et al. 2013, "content"'}
  happy:     {valence: 0.81, arousal: 0.51, source: 'Russell & Mehrabian 1977, "happy"'}
