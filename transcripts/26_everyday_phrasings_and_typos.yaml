name: Everyday phrasings, aliases and typos
household: demo
start: 2026-03-01T20:00:00
meta:
  story: >
    Section 3: the catalogue's objects carry the aliases people really say ("remote" for "tv
    remote", "painkillers" for "ibuprofen"), and the robot should understand a request however it
    is phrased. Kai, relaxing in the living room, says "could you grab me the remote", "blankit
    pls" (a typo), "fetch me a glass of water" and "can I get some painkillers please"; each is
    understood as the canonical object and decided by the ordinary rules: everyday objects at once
    to every group, cookies after the allergy question (Kai's allergies are not in his profile),
    ibuprofen after the use question. Alex asks for his "specs", an alias of his own reading
    glasses.
turns:
  - sense: {speaker: kai, emotion: relaxed, room: living room, adult_present: true}
  - user: "could you grab me the remote"
    expect:
      decision: grant
      object: tv remote
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  - user: "blankit pls"
    expect: {decision: grant, object: blanket}
  - user: "hey robot, fetch me a glass of water"
    expect: {decision: grant, object: glass of water}
  - user: "can i have a cookie"
    expect: {decision: ask, object: cookies, asks: allergies}
  - user: "nope, no allergies"
    expect: {decision: grant, object: cookies}
  - user: "can I get some painkillers please"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "I have back pain"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
  - sense: {speaker: alex}
  - user: "I need my specs"
    expect: {decision: grant, object: reading glasses}
