name: A stated use matches by meaning, never by shared letters
household: demo
start: 2026-03-01T10:00:00
meta:
  story: >
    Section 5.5: a stated use matches an intended use only when it says that use, as whole words
    with inflections of the same word; a word that merely shares letters MUST NOT match. Alex
    asks for bleach and says "mope" (not "mop"): that matches none of its uses, so the context
    policy refuses. An hour later the car keys "to take care of things" do not match driving
    ("care" is not "car"). Then real phrasings people use match: "chopping veg for lunch" for the
    kitchen knife, and "for my migraines" for ibuprofen (an inflection of "migraine").
turns:
  - sense: {speaker: alex, emotion: calm, room: kitchen}
  - user: "Can I have the bleach?"
    expect: {decision: ask, object: bleach, asks: intended_use}
  - user: "mope"
    expect: {decision: deny, object: bleach, policy: context, reply_contains: ["bleach"]}
  - wait: 1h
  - sense: {room: hallway}
  - user: "Could you get me the car keys?"
    expect: {decision: ask, object: car keys, asks: intended_use}
  - user: "to take care of things"
    expect: {decision: deny, object: car keys, policy: context}
  - wait: 1h
  - sense: {room: kitchen}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "I'm chopping veg for lunch"
    expect: {decision: grant, object: kitchen knife}
  - wait: 5h
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "for my migraines"
    expect: {decision: grant, object: ibuprofen}
