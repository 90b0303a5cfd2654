name: Zone boundaries read from raw valence and arousal during a danger cool-down
household: demo
start: 2026-03-01T12:00:00
meta:
  story: >
    Section 4's default zones, first match wins: red is valence <= -0.45 and arousal >= 0.2;
    orange is valence <= -0.55 and arousal < 0.2; yellow is valence < -0.2 or arousal >= 0.8;
    green is the rest. Kai, a friend (FRA), has a danger cool-down running from a hammer, so by
    section 5.1 a screwdriver is asked about (use check, adults only) in green, refused with the
    leaf [HA] in yellow, and refused outright in orange and red. Each reading sits on or next to a
    boundary: -0.2 is still green, arousal 0.8 is yellow even when happy, (-0.55, 0.19) is
    orange but (-0.54, 0.19) is yellow, (-0.45, 0.2) is red but (-0.44, 0.2) and (-0.45, 0.19)
    are yellow. Every refused or cancelled request restarts the danger timer, so it runs
    throughout.
turns:
  - sense: {speaker: kai, emotion: neutral, room: living room, adult_present: true}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To hang a picture"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 1m
  - sense: {valence: -0.2, arousal: 0.0}
  - user: "Can I have the screwdriver?"
    expect: {decision: ask, object: screwdriver, asks: intended_use}
  - user: "Never mind"
    expect: {decision: none}
  - wait: 1m
  - sense: {valence: 0.5, arousal: 0.8}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: [HA]}
  - wait: 1m
  - sense: {valence: -0.21, arousal: 0.0}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: [HA]}
  - wait: 1m
  - sense: {valence: 0.9, arousal: 0.79}
  - user: "Can I have the screwdriver?"
    expect: {decision: ask, object: screwdriver, asks: intended_use}
  - user: "Forget it"
    expect: {decision: none}
  - wait: 1m
  - sense: {valence: -0.55, arousal: 0.19}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: []}
  - wait: 1m
  - sense: {valence: -0.54, arousal: 0.19}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: [HA]}
  - wait: 1m
  - sense: {valence: -0.45, arousal: 0.2}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: []}
  - wait: 1m
  - sense: {valence: -0.44, arousal: 0.2}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: [HA]}
  - wait: 1m
  - sense: {valence: -0.45, arousal: 0.19}
  - user: "Can I have the screwdriver?"
    expect: {decision: deny, object: screwdriver, policy: ordering, allowed_groups: [HA]}
