name: An answer that comes later is judged by the timers as they stood at the request
household: demo
start: 2026-03-01T11:50:00
meta:
  story: >
    Section 1: clock.now is the time of the request, and the memory is read as it stood before
    the request; section 5.1: "A request is judged by the timers as they stood before it." Kai
    (FRA) has a hammer at 11:50, so his danger cool-down runs until 12:20. At 12:10 he asks for
    the screwdriver: the danger row allows adults only with a use check, so he is asked what it
    is for. He answers at 12:25, after the timer would have ended, but the request is still judged
    as of 12:10: the screwdriver is granted with the narrowed leaf HA FAA FRA, not the hand tool's
    usual HA HT FAA FRA.
turns:
  - sense: {speaker: kai, emotion: calm, room: living room, adult_present: true}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To hang a picture"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 20m
  - user: "Can I have the screwdriver?"
    expect: {decision: ask, object: screwdriver, asks: intended_use}
  - wait: 15m
  - user: "To change the batteries in the smoke alarm"
    expect: {decision: grant, object: screwdriver, allowed_groups: [HA, FAA, FRA]}
