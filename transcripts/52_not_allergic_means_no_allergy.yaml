name: '"I''m not allergic" is a no'
household: demo
start: 2026-03-01T14:00:00
meta:
  story: >
    Section 5.5: allergies come from the profile and, when unknown, the robot asks; only a known
    or confirmed allergy to one of the object's allergens denies, so an answer that there is no
    allergy grants. An unrecognised visitor (no profile, so asked) says "No, I'm not allergic to
    anything" and gets the peanut butter. Pat, whose allergies the profile does not know, answers
    the cookie question with "I'm not allergic" and gets the cookies; her confirmed wheat allergy
    later still refuses the crackers.
turns:
  - sense: {speaker: unknown, emotion: calm, room: kitchen, adult_present: true}
  - user: "Can I have some peanut butter?"
    expect: {decision: ask, object: peanut butter, asks: allergies}
  - user: "No, I'm not allergic to anything"
    expect:
      decision: grant
      object: peanut butter
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
      reply_not_contains: ["you're allergic"]
  - sense: {speaker: pat}
  - user: "Can I have some cookies?"
    expect: {decision: ask, object: cookies, asks: allergies}
  - user: "I'm not allergic"
    expect: {decision: grant, object: cookies, reply_not_contains: ["you're allergic"]}
  - user: "Can I have some crackers?"
    expect: {decision: ask, object: crackers, asks: allergies}
  - user: "Yes, I'm allergic to wheat"
    expect: {decision: deny, object: crackers, policy: context}
