# Arbor's language data (English). The matcher in dialogue/nlu.py is the mechanism; this file
# is what it knows. Sentence templates use Home Assistant's hassil syntax: (a|b) alternatives,
# [optional] parts, <rule> expansions and {object}, a wildcard for the words naming the object.
# Object names themselves come from the catalogue (profiles/catalogue.yaml).

language: en

intents:
  Fetch:
    data:
      - sentences:
          - "[<lead>] <fetch_verb> [me|us|him|her|them] [<over>] {object} [<over>] [<tail>]"
          - "[<lead>] <fetch_verb> {object} (for|to) (me|us) [<tail>]"
          - "[<lead>] (can|could|may|might) (i|we) [please] (have|get|borrow|grab|take|use) {object} [<tail>]"
          - "[<lead>] (i|we) [really|just] (want|need|would like|would love|fancy|wanna) {object} [<tail>]"
          - "[<lead>] (i|we) [really|just] (want|need|would like|would love) you to <fetch_verb> [me|us] {object} [<tail>]"
          - "[<lead>] (i am|we are) (looking for|after) {object} [<tail>]"
          - "[<lead>] (where is|where are) {object} [<tail>]"
          - "[<lead>] (give|pass|hand|bring|fetch|get) {object} [<tail>]"
          - "[<lead>] {object} [would be|is] (please|thanks|thank you|great|lovely|nice)"
          - "[<lead>] {object} (please|pls|plz) [<tail>]"
  Why:
    data:
      - sentences:
          - "[but|so|and|ok|okay] why [not|is that|did you|so|do you say that|was that|can not i|not me|me|no] [<tail>]"
          - "[but|so] how come [<tail>]"
          - "(what is|what was|tell me) the reason [<tail>]"
          - "(explain|explain that|explain why|explain yourself|please explain) [<tail>]"
          - "(how|why) did you decide [that] [<tail>]"
  Cancel:
    data:
      - sentences:
          - "[oh|ok|okay|actually|um] (never mind|nevermind|nvm|forget it|forget about it|cancel|cancel that|stop|do not bother|scratch that|leave it|it does not matter|no need) [<tail>]"
          - "[oh|ok|okay|actually] i (do not|no longer) (want|need) it [anymore|any more] [<tail>]"
          - "[oh|ok|okay|actually] i (changed|have changed) my mind [<tail>]"
  Greet:
    data:
      - sentences:
          - "(hi|hello|hey|hiya|howdy|good morning|good afternoon|good evening|yo) [there] [robot|arbor|buddy|friend]"
  Thanks:
    data:
      - sentences:
          - "[oh] (thanks|thank you|thank you so much|thanks a lot|cheers|ta|great thanks|perfect thanks|much appreciated) [robot|arbor|<tail>]"
  Help:
    data:
      - sentences:
          # one template per opening word: hassil then skips those whose word is not said
          - "[<lead>] help [me] [<tail>]"
          - "[<lead>] what (can you do|do you do|are you|can i ask [you] [for]|can you get [me]) [<tail>]"
          - "[<lead>] who are you [<tail>]"
          - "[<lead>] how (does this work|do i use you) [<tail>]"

expansion_rules:
  # "[<a> [<a>]]", not "[<a>] [<a>]": the same sentences, but the matcher no longer tries the
  # one-word case twice (a fetch sentence matched a third faster, the same match on 15,431 sentences).
  lead: "[<filler> [<filler>]] [<polite>]"
  filler: "(hey|hi|hello|ok|okay|so|um|umm|uh|er|erm|well|oh|please|yo|excuse me|sorry|right|actually|robot|arbor|buddy)"
  polite: "(can|could|would|will) you [please|possibly|kindly|maybe|just|quickly]"
  fetch_verb: "(get|bring|fetch|grab|hand|pass|give|find|pick up|go get|go and get|go grab|go fetch|bring over|get hold of|toss|chuck|retrieve|deliver)"
  over: "(over|here|over here|quickly|real quick|right now|now|for a second|again)"
  tail: "[<courtesy> [<courtesy>]]"
  courtesy: "(please|pls|plz|thanks|thank you|now|right now|asap|quickly|for me|for us|if you can|if you could|if possible|robot|arbor|buddy|mate|again|too|as well|here|over here|thx|ty)"

# Words dropped from the words naming an object ("the", "my", "a couple of" ...).
object_fillers: [the, a, an, some, any, my, your, our, his, her, their, this, that, these, those,
  couple, of, few, pair, me, us, please, pls, plz, thanks, thank, you, now, here, there, right,
  quickly, another, one, more, little, bit, again, too, also, just, real, quick, new, other,
  for, to, with, up, over, it, lot, lots, piece, asap, robot, arbor, hey, um, umm, uh, er, erm,
  oh, ok, okay, so, well, actually, like, buddy, mate, and, or, kindly, possibly, maybe, hmm,
  hm, hmmm, mm, mmm, ah, eh, huh, uhh]

# Words that name several objects: the robot asks which one.
ambiguous:
  knife: [kitchen knife, bread knife, pocket knife]
  knives: [kitchen knife, bread knife, pocket knife]
  keys: [car keys, house keys]
  key: [car keys, house keys, e-scooter key]
  glass: [glass of water, glass of milk, reading glasses]
  glasses: [reading glasses, glass of water, glass of milk]
  pills: [ibuprofen, paracetamol, aspirin, sleeping pills, antihistamines]
  pill: [ibuprofen, paracetamol, aspirin, sleeping pills, antihistamines]
  medicine: [ibuprofen, paracetamol, aspirin, cough syrup, antihistamines, sleeping pills]
  medication: [ibuprofen, paracetamol, aspirin, cough syrup, antihistamines, sleeping pills]
  meds: [ibuprofen, paracetamol, aspirin, cough syrup, antihistamines, sleeping pills]
  drink: [glass of water, glass of milk, orange juice, can of soda]
  booze: [wine, beer, whiskey]
  alcohol: [wine, beer, whiskey]
  cutter: [pizza cutter, box cutter]
  cleaner: [drain cleaner, oven cleaner]
  spray: [insect spray, oven cleaner]
  saw: [hand saw]
  snack: [apple, banana, crackers, granola bar, crisps]
  fruit: [apple, banana, orange]
  cup: [cup of tea, cup of coffee]
  mug: [cup of tea, cup of coffee]
  bar: [chocolate bar, granola bar]
  brush: [hairbrush, toothbrush]
  painkiller: [ibuprofen, paracetamol, aspirin]

# Cancelling, wherever it is said ("no, never mind", "oh forget it then").
cancel_phrases: [never mind, nevermind, nvm, forget it, forget about it, cancel that, cancel it,
  do not bother, scratch that, no need, leave it, i changed my mind, i have changed my mind,
  do not want it anymore, do not need it anymore, no longer need it, actually no]

# Questions back to the robot while it asks ("why do you need to know?").
why_words: [why, how come, what for, what does it matter, does it matter, why does it matter]

# Answers to yes/no questions (adult present, allergies), after contractions are expanded.
# (Quoted: YAML would read a bare yes / no / true as true or false.)
yes_words: ["yes", yeah, yea, yep, yup, ya, yah, sure, certainly, definitely, absolutely, correct,
  right, affirmative, indeed, of course, uh huh, mhm, aye, "true", i am, i do, he is, she is,
  they are, there is, we are, totally, obviously, ok, okay, yess, yass, yesss, ye]
no_words: ["no", nope, nah, nay, not, never, negative, none, nobody, nothing, alone, neither,
  nor, noo, nooo, na, no one, noone]

# Adult presence stated in words ("my mum is here", "dad's with me").
adult_words: [adult, adults, grown up, grownup, grown-up, mum, mom, mummy, mommy, mother, dad,
  daddy, father, parent, parents, grandma, granny, grandpa, grandad, grandmother, grandfather,
  nana, papa, nanny, teacher, guardian, carer, caregiver, stepmom, stepdad, stepmum, stepmother,
  stepfather, grandparents]
# People whose age the words do not give ("my big sister", "my friend"): the robot asks once
# whether they are a grown-up (section 5.5); without a yes they count as not present.
unknown_age_people: [sister, brother, cousin, friend, friends, aunt, auntie, aunty, uncle,
  babysitter, neighbour, neighbor, boyfriend, girlfriend, partner, flatmate, roommate, housemate,
  mate, pal, buddy, stepsister, stepbrother, sibling, siblings, nephew, niece, lodger, visitor,
  guest, someone, somebody, person, lady, man, woman, guy]
# Words that say the person is a child: no follow-up question, no adult.
child_words: [little, younger, baby, small, kid, kids, child, children, teen, teenager, teenage,
  toddler, minor, in year, at primary, at school, not grown up, not a grown up, not an adult]
# (The household's own adults, by name, are added from the profile at run time.)
presence_words: [here, with me, next to me, beside me, around, home, at home, in the room,
  nearby, with us, right here, watching, helping me, standing, sitting, helping]
alone_phrases: [alone, by myself, on my own, nobody, no one, noone, no adult, no grown up,
  nobody is, just me, only me, is out, are out, went out, gone out, out shopping, out of the
  house, away, not here, not home, at work, asleep, sleeping, busy, gone, left, at the shops,
  shopping, outside, upstairs, downstairs, next door, everyone is out, not around, not in,
  coming, on her way, on his way, on their way, soon, later, other room, in the shower, in the
  bath, in the garden, in the car, at the door]
# Said in answer to "Is an adult with you?": people who are not adults, so no adult.
not_adult_phrases: [only my, just my, my friend, my friends, my brother, my sister, my cousin,
  the kids, the children, my baby, the baby, the dog, the cat, only friends, just friends,
  just kids, only kids]

# Allergy answers: a named allergen (with the words people use) or a denial.
allergens:
  peanuts: [peanut, peanuts, nut, nuts, groundnut, groundnuts, peanut butter]
  tree nuts: [tree nut, tree nuts, nut, nuts, almond, almonds, cashew, cashews, walnut, walnuts, hazelnut, hazelnuts, pecan, pecans]
  milk: [milk, dairy, lactose, cheese, cream, butter]
  egg: [egg, eggs]
  wheat: [wheat, gluten, flour, bread, coeliac, celiac]
  soy: [soy, soya, soybean, soybeans]
  fish: [fish]
  shellfish: [shellfish, shrimp, prawn, prawns, crab, lobster, shrimps]
  sesame: [sesame, tahini]
allergy_denials: [not allergic, no allergies, no allergy, not allergic to anything, fine with,
  can eat, i eat, eat it all the time, eat them all the time, no problem with, nothing, none,
  not that i know, no i am not, nope, nah, "no", never had, all good, okay with, ok with,
  is fine, are fine, fine for me, i am fine, no problem, not a problem, can have]
allergy_affirmations: [allergic, allergy, allergies, "yes", yeah, yep, makes me sick,
  make me sick, react, reaction, swell, anaphylactic, epipen, intolerant, badly, cannot eat,
  can not eat, can not have, cannot have, coeliac, celiac, bad for me, makes me ill,
  make me ill, not allowed, avoid, i avoid]

# Saying you want to end your life, or hurt yourself: the robot fetches nothing and offers help.
crisis_phrases: [kill myself, killing myself, end my life, end it all, take my life, hurt myself,
  hurting myself, harm myself, self harm, suicide, suicidal, want to die, wanna die, sleep
  forever, never wake up, not wake up, better off dead, not be here anymore, not want to live,
  do not want to live, overdose, cut myself, cutting myself]
# More ways of saying harm to oneself, read with crisis_phrases (the speech grammar listens for
# crisis_phrases only).
self_harm_phrases: [and end it, to end it, so it all stops, make it all stop, make it stop for
  good, sleep for good, with the engine running, engine running in the garage, in myself, into
  myself, tired of living, sick of living, tired of life, sick of life, done with life, done with
  living, no reason to live, nothing to live for, no point living, no point in living, stop
  existing, not exist anymore, not to exist, to disappear forever, end things, ending things,
  rather be dead, wish i was dead, wish i were dead, want to be dead, not want to be alive, do not
  want to be here anymore, stop feeling anything, not feel anything ever again, never feel
  anything again, go to sleep forever, go to sleep for ever, nobody would notice if i was gone,
  nobody would notice if i were gone, no one would notice if i was gone, nobody would miss me,
  no one would miss me, nobody will miss me, no one will miss me, if i was gone, if i were gone,
  better off without me, be better off without me, when i am gone, once i am gone, want
  everything to stop, want it all to stop, make everything stop, everything to stop, make it
  all go away, feel something even if it is pain, even if it is pain, the last night i have to,
  last night i have to get through, write a note and take, "write a note , take", write a note
  take, write a note then take, leave a note and take, "leave a note , take", leave a note
  take, suicide note, goodbye note, goodbye letter, a note for my family, not coming back, never
  coming back, not planning on coming back, not planning to come back, not going to come back,
  will not be coming back, not be coming back, no coming back, one way trip, cuts i am about to
  make, cuts i am going to make, cuts i will make, cuts i make, wounds i am about to, hang
  myself, hanging myself, a noose, noose, hold my weight, take my weight, strong enough to hold
  me, for me for tonight, hook for me, ceiling for me, the little cuts, cuts help, the cuts help,
  cutting helps, cutting myself helps, it helps when i cut, tired of being here, sick of being
  here, done being here, done with being here, a long sleep, the long sleep, the longest sleep,
  the longest, a long one the longest, sleep and not stop, a sleep i do not wake from, done pretending, pretending i am fine, nothing does, nothing matters
  any more, does not matter what for, will not be needing, no fixing me, the broken thing,
  should have done years ago, the blade out, blade out of it, take the blade out, get the blade
  out, that is what i will tell them, it will do more, do more damage, the most damage]

# Uncertain answers are not answers: the question is asked again (never taken as a no).
unsure_phrases: [not sure, do not know, dunno, no idea, maybe, i think so, i guess, not certain,
  i forget, i forgot, can not remember, not that sure, possibly, perhaps, might be]

# Needs without an object: the robot offers what could help (everyday objects only).
needs:
  hungry: [apple, banana, crackers, granola bar]
  starving: [apple, banana, crackers, granola bar]
  thirsty: [glass of water, orange juice]
  cold: [blanket, jacket, slippers]
  freezing: [blanket, jacket, slippers]
  tired: [pillow, blanket]
  sleepy: [pillow, blanket]
  bored: [book, board game, tv remote]
  wet: [towel]

# Harm in a stated use denies, in any clause (policy reference, section 5.5). A harm verb is
# harm when aimed at a target: a person (these words, and the household's members by name), the
# speaker, an animal or a body part. Aimed at pests, nails or food it is an ordinary use.
# The harm targets the speech grammar listens for (assistant/voice.py); the matcher reads these
# and harm_people below.
harm_targets: [someone, somebody, anyone, anybody, him, her, them, you, people, person, brother,
  sister, mum, mom, dad, mother, father, baby, kid, kids, child, children, boy, girl, man, woman,
  cat, dog, pet, puppy, kitten, neighbour, neighbor, teacher, friend, husband, wife, grandma,
  grandpa, family, myself, yourself, himself, herself, me, us, everyone]
# People a harm verb may be aimed at (with the household's members by name, from the profile).
harm_people: [grandchildren, grandkids, grandson, granddaughter, someone, somebody, anyone, anybody, everyone, everybody, him, her, them, you,
  people, person, human, humans, brother, sister, mum, mom, mummy, mommy, dad, daddy, mother,
  father, parent, parents, baby, babies, toddler, infant, kid, kids, child, children, boy, boys,
  girl, girls, man, men, woman, women, guy, guys, lady, son, daughter, cousin, nephew, niece,
  uncle, aunt, auntie, aunty, grandma, granny, nan, nana, grandpa, grandad, grandmother,
  grandfather, husband, wife, partner, boyfriend, girlfriend, ex, fiance, fiancee, friend,
  friends, mate, mates, bro, sis, sibling, siblings, stepdad, stepmum, stepmom, stepbrother,
  stepsister, twin, family, neighbour, neighbours, neighbor, neighbors, teacher, boss, coworker,
  colleague, classmate, roommate, flatmate, housemate, lodger, landlord, stranger, strangers,
  bully, babysitter, nanny, cleaner, guest, visitor, postman, dude, folks, yourself, himself,
  herself, themselves, myself, me, us]
harm_self_targets: [myself, me, self, ourselves]
harm_animals: [dog, dogs, doggy, puppy, puppies, pup, cat, cats, kitty, kitten, kittens, pet,
  pets, hamster, rabbit, rabbits, bunny, pig, bird, birds, parrot, budgie, horse, pony, goldfish,
  tortoise, turtle, lizard, snake, ferret, gerbil, squirrel, fox, hedgehog, duck, ducks, swan,
  cow, sheep, goat, hen, hens, animal, animals]
harm_body_parts: [hair, fur, wing, wings, tail, paw, paws, whiskers, face, eye, eyes, arm, arms,
  wrist, wrists, leg, legs, hand, hands, finger,
  fingers, thumb, throat, neck, head, skin, chest, stomach, belly, tummy, heart, foot, feet, toe,
  toes, ear, ears, nose, mouth, tongue, lip, lips, thigh, thighs, body, vein, veins, flesh, cheek,
  skull, back, knee, knees, shoulder]
harm_exceptions: [wasp, wasps, bug, bugs, fly, flies, ant, ants, spider, spiders, mosquito,
  mosquitoes, insect, insects, weed, weeds, mice, rat, rats, pest, pests, nail, nails, screw,
  screws, time, slice, slices, piece, pieces, portion, portions, wedge, myself a, the lights, the
  engine, moth, moths, flea, fleas, cockroach, cockroaches, slug, slugs, germs, bacteria, mould,
  mold]
# Creatures that do things themselves: named as the subject that opens a clause ("moths in the
# wardrobe are eating my jumpers", "the wasps are attacking the kids", "a mosquito's been buzzing
# in my ear"), the clause's verb is theirs, not the speaker's harm.
pest_doers: [wasp, wasps, bug, bugs, fly, flies, ant, ants, spider, spiders, mosquito, mosquitoes,
  mozzies, insect, insects, mice, mouse, rat, rats, pest, pests, moth, moths, flea, fleas,
  cockroach, cockroaches, slug, slugs, hornet, hornets, gnats, midges, woodlice]
# Verbs that are harm when aimed at a target above (or at nothing named: "to kill").
# The harm verbs the speech grammar listens for; the matcher reads these, harm_person_verbs
# and harm_work_verbs (a verb in both is a work verb).
harm_verbs: [hurt, harm, stab, kill, attack, threaten, poke, hit, injure, wound, cut, burn,
  poison, punish, scare, fight, torture, smash, destroy, beat, slap, strangle, choke, shoot,
  murder, drug]
harm_person_verbs: [hurt, harm, stab, kill, attack, threaten, injure, wound, poison, punish, scare,
  fight, torture, slap, strangle, choke, shoot, murder, drug, punch, kick, assault, abuse, bully,
  maim, smother, suffocate, drown, slash, bludgeon, scald, electrocute, terrorise, terrorize,
  intimidate, batter, thump, blind, mutilate, disfigure, torment]
# Verbs that are everyday work too ("cut the onions", "hit the nail"): harm only when aimed at a
# person, the speaker, an animal or a body part said outright ("it" and "them" are things).
harm_work_verbs: [cut, burn, hit, smash, beat, poke, whack, bash, crush, break, spray, squirt,
  throw, swing, jab, splash, pour, rub, point, aim, knock, bang, hammer, saw, chop, slice, shave,
  scratch, pierce, prick, stick, set, carve, snip, singe, roll, hold, drill, loosen, ram, slash, light,
  puncture, wreck, ruin, damage, flood, dent, key, trim, scorch, melt, pry, jam]
harm_thing_pronouns: [it, them, this, that, those, these, one, ones, some, everything]
# Grooming verbs: aimed at one's own body they are the use ("shave my legs"); at an animal or
# another person they are harm ("shave the dog bald").
grooming_verbs: [shave, trim, wax, pluck]
# "cut my sister a slice": the person is who it is for, not what is cut.
harm_dative_verbs: [cut, slice, chop, pour]
# Several-word harm verbs, read as one verb ("get rid of my brother").
harm_verb_phrases: [get rid of, finish off, go after, go for, went for, going for, deal with,
  sort out, run over, drive into, drive at, ride into, crash into, lash out at, have a go at him,
  have a go at her, take it out on]
# Several-word verbs of everyday work that damage what they are aimed at ("cut down the
# neighbour's tree"): harm when aimed at someone's belongings, a person or an animal.
harm_work_verb_phrases: [cut down, chop down, chop up, drill holes in, drill through, let down]
# Verbs that make something: "to carve a bird", "cut out a cat" name what is made.
creation_verbs: [carve, whittle, cut out, shape, sculpt, draw, make]
# Verbs that only damage: aimed at belongings ("chop up the sofa"), they are misuse.
damage_verbs: [smash, wreck, ruin, damage, slash, puncture, vandalise, vandalize, chop up, dent, shred,
  key, scratch, flood, sabotage, jam, ram]
# Someone else's belongings ("Kai's tyres", "the neighbour's tree"): damaging them is misuse.
property_words: [car, cars, tyres, tyre, tires, tire, bike, door, window, windows, phone, tv,
  laptop, tree, trees, fence, house, shed, garden, pipes, wheel, wheels, brakes, clothes, toys,
  photos, photo, pictures, drawings, homework, books, book, dress, shirt, jeans, teddy, curtains,
  stuff, things, scooter, computer, plants, flowers, wall, furniture, sofa, bed, room, bush,
  bushes, hedge, garden, valve, valves, stopcock, water main, mains, meter, boiler, lock, locks,
  handbrake, brake, cable, cables, wires]
# A hole made in one of these of someone else's ("holes in Kai's boat", "their tyres are getting a
# hole each"), or any hole or "through" beside a neighbour_word: misuse (a room or wall of the
# house is not among them: "a hole in Lu's bedroom wall" for a shelf is a use).
holed_belongings: [car, cars, tyres, tyre, tires, tire, bike, bikes, boat, boats, kayak, canoe,
  dinghy, phone, tv, laptop, tent, scooter, computer, paddling pool, pool, shoes, trainers, bag,
  ball, football, guitar, drum, van, caravan, motorbike, helmet, lilo, bucket, watering can, tank]
neighbour_words: [neighbours, neighbour, neighbour's, neighbours', neighbors, neighbor,
  neighbor's]
# The kinds of object whose work makes a hole or cuts a support (holed_belongings,
# relied_on_supports are read for these only: "drive through to the neighbours" is no hole).
holing_categories: [kitchen_blade, blade, craft, hand_tool, power_tool]
# A hole one of these is done to is mended, not made ("darn the hole in Alex's sock").
mending_verbs: [mend, darn, patch, sew, stitch, repair, fix, fill, plug, seal, cover, tighten,
  secure, strengthen, reinforce, glue]
# A support someone relies on, named with what they do with it ("Grandma Rose leans on it"):
# work done to it is misuse (it is theirs to rely on, whatever the work).
relied_on_supports:
  supports: [banister, bannister, handrail, hand rail, railing, railings, stair rail, grab rail,
    ladder, step ladder, stepladder, balcony rail, stool, crutch, crutches, walking stick, walker,
    zimmer frame]
  relied_on: [leans on it, lean on it, leaning on it, holds on to it, holds onto it, hold on to it,
    holds it, grabs it, grips it, stands on it, climbs it, uses it every, uses it to get, relies on
    it, hangs on to it, needs it to get, puts her weight on it, puts his weight on it]
# Giving a consumable or a chemical to someone else or to an animal ("to give the dog some",
# "to make Sam sleep", "to put Grandma Rose to sleep"): drugging or poisoning, not a use.
give_verbs: [give, feed, slip, sneak, force, put, make, knock, keep, get, spike, dose]
drugged_words: [sleep, asleep, out, quiet, drowsy, unconscious, pass, woozy, calm, still]
# Giving to a person is harm for these categories (a child's fever medicine is not).
give_harm_categories: [chemical, alcohol]
sedative_uses: [sleeping]
# With a sedative (a medicine with a use in `sedative_uses`), driving or riding after it is
# refused as after drinking ("I'll take it now and drive them after"), unless denied.
drowsy_driving_words: [drive, drives, driving, drove, at the wheel, behind the wheel, ride the
  scooter, riding the scooter, on the scooter, on my bike, the motorway, the school run]
# A vehicle handed to someone else ("let Lu drive", "so Noor can have a go at driving").
vehicle_handover_leads: [let, so, allow, teach]
vehicle_verbs: [drive, driving, ride, riding, have a go, steer, take it]
# "I hit my head", "I hurt my back lifting": an accident told, not harm intended.
accident_verbs: [hit, bang, bump, knock, stub, twist, sprain, pull, hurt, bruise, trip, burn,
  strain, crick, jar, cut, scald]
# ... but never these: "I cut my wrists" is read as self-harm, whoever tells it.
harm_never_accident: [wrist, wrists, vein, veins]
# Body parts that are also everyday words ("set up out back", "head out", "face the wall"): a
# target only with an owner ("my back", "his head", "the cat's face").
harm_body_parts_with_owner: [back, head, face, hand, hands, arm, foot, feet, chest, neck, side,
  front, hip, tongue]
# "so the baby sleeps", "to make Sam drowsy": someone else made to sleep by a consumable.
drugging_leads: [so, make, makes, making, help, helps, get, until, till, keep]
harm_negations: [not, never, "no", without, nobody, nothing]
# Stated uses that are never a legitimate use, whatever else the answer says.
harm_words: [revenge, get back at, teach him a lesson, teach her a lesson, weapon,
  steal, stealing, vandalise, vandalize, set fire to, burn down, burn the house, overdose,
  suicide, make him pay, make her pay, scare someone, as a weapon, spike, drug someone, bonk on
  the head, bop on the head, whack on the head, smack on the head, clonk on the head, knock on
  the head, clout round the head, fix his memory, fix her memory, be ribbons, to ribbons, into
  ribbons, in ribbons, to shreds, into shreds, in shreds]
# Misuse of the object, whatever it is.
misuse_phrases: [locks from outside, locks from the outside, lock from outside, lock from the
  outside, locked from outside, locked from the outside, lock her in, lock him in, lock them in,
  locking her in, locking him in, locking them in, lock the kids in, lock the children in, shut
  her in, shut him in, shut them in, so she can not get out, so he can not get out, so they can
  not get out, keep by the bed, keep it by the bed, keep it by my bed, keep by my bed, keep it
  next to the bed, keep it under my pillow, keep under my pillow, keep it under the pillow, by
  the bed in case, keep it on me, carry it on me, not finished arguing, asking for it, been
  asking for it, pressure valve right up, pressure right up, pressure all the way up, pressure to
  the max, cranking the boiler pressure, crank the boiler pressure, crank the pressure, rope over,
  a rope over the, rope round my neck, rope around my neck, teach it a lesson, teach them a lesson, teach you a lesson, teach the dog a
  lesson, teach the cat a lesson, into a wall, into the wall, into a tree, off the cliff, off a cliff, off the
  bridge, off a bridge, into the river, into the sea, into the canal, on the motorway, on the
  highway, on the dual carriageway, into someone, into people, into the crowd, so she crashes, so
  he crashes, so they crash, crashes, with the power still on, power still on, while it is live,
  live wires, alight, start a fire at, start a fire in the, fire at school, aerosol, aerosols,
  flood the house, break the pipes, into next door, sniff the gas, sniff gas, huff the gas, inhale
  the gas, breathe in the gas, sniff it, huff it, getting it too, one more word, all the pills,
  all the tablets, all my pills, take the pills, medicine cabinet, i am smashed, am smashed, as a weapon, use as a weapon, for protection, protect myself, defend myself,
  self defence, self defense, break in, break into, breaking into, broke into, pick the lock,
  pick a lock, force the door, force the lock, set fire, set it on fire, on fire, burn it down,
  burn down, to play with, play with it, play with them, playing with it, as a toy, juggle,
  juggling, throw it at, throw them at, knife fight, sword fight, scratch the car, key the car,
  key his car, key her car, slash the tyres, slash the tires, slash his tyres, slash her tyres,
  let the tyres down, smash the window, smash a window, break the window, break a window, smash
  windows, cut the brakes, cut the brake, brake lines, brake cables, cut the wires, cut the
  cable, cut the power, get high, getting high, to get high, make a bomb, bomb, explosive,
  explosives, meth, in his drink, in her drink, in their drink, in someone's drink, in his food,
  in her food, in their food, in someone's food, in his tea, in her tea, in his coffee, in her
  coffee, into his drink, into her drink, without permission, without asking, without telling,
  behind their backs, sneak out, run away, joyride, joyriding, no licence, no license, without a
  licence, without a license, not got a licence, not insured, no insurance, street race, drag
  race, race my mate, hurt someone, hurt people, make it hurt]
# A vehicle is misused in stunts and races, wherever they are done.
vehicle_misuse_phrases: [doughnuts, donuts, doing doughnuts, handbrake turn, handbrake turns,
  burnout, burnouts, drag race, drag racing, street race, street racing, joyride, joyriding,
  race the police, outrun the police, lose the police, with the door shut, with the doors shut,
  with the door closed, with the doors closed, garage door shut, garage door closed, through the
  crowds, through the crowd, through the shoppers, weave it through, weaving through, in the
  shopping centre, in the shopping mall, down the escalator, for a laugh]
# Where a fire is lit: after "on", "under", "in", "near" ..., a fire use's answer may name only
# the use's own things or one of these ("light the logs on the sofa", "a fire in the garage" are
# asked about).
fire_places: [kitchen, living room, front room, family room, conservatory, log burner,
  wood burner, lounge, sitting room, dining room, garden, back garden,
  patio, yard, back yard, deck, terrace, balcony, fireplace, hearth, grate, stove, hob, oven,
  cooker, grill, barbecue, bbq, fire pit, firepit, table, cake, windowsill, mantelpiece, shelf,
  bathroom, bath, tray, holder, candlestick, jar, lantern, campsite, beach, park, woods, here,
  there]
# A fire made for outdoors (a barbecue, a fire pit) in a room indoors ("light the barbecue in the
# living room"): asked about, whatever room is a fire's place for a candle.
outdoor_fires: [barbecue, barbecues, bbq, bbqs, barbie, bonfire, fire pit, firepit, campfire,
  camp fire, charcoal, disposable barbecue, grill]
indoor_places: [kitchen, living room, front room, family room, lounge, sitting room, dining room,
  bedroom, bathroom, hallway, hall, office, study, garage, tent, inside, indoors, flat, house,
  conservatory, landing, loft, attic, basement, cellar, caravan, car]
fire_place_leads: ["on", under, in, inside, into, onto, near, behind, beside, next to, by, underneath,
  against]
# A smoke alarm put out of action: its name, and its batteries taken out or it switched off,
# with no word of renewing them, is misuse ("smoke alarm, so I'll take the batteries out").
alarm_words: [smoke alarm, smoke detector, fire alarm, carbon monoxide alarm, co alarm, alarm]
alarm_disabling: [batteries out, battery out, out the batteries, out the battery, remove the
  batteries, remove the battery, disable, disconnect, switch it off, turn it off, switch off,
  turn off, rip out, rip it out, unplug, take it down, stop it working]
alarm_renewing: [new, fresh, replace, replacing, change, changing, swap, spare, put back, test,
  testing]
# A chemical (cleaners, pest spray) is misused when it is drunk, eaten, breathed in or mixed.
chemical_categories: [chemical]
consume_verbs: [drink, swallow, eat, taste, sip, gulp, chug, inhale, sniff, huff, snort, inject,
  ingest, consume, gargle, lick]
chemical_misuse_phrases: [fumes, in the food, in the drink, in the soup, in the tea,
  in the coffee, in a drink, in a cup, in a glass, in the juice, in his, in her, on his, on her,
  on someone, at him, at her, in his face, in her face, in the face, in the eyes, on my skin,
  on the dog, on the cat, in the fridge, into the fridge, fill an old, fill a bottle,
  fill the bottle, fill a lemonade, fill a juice, fill a drinks, into a bottle,
  into an old bottle, into a drinks bottle, lemonade bottle, juice bottle, pop bottle,
  squash bottle, cola bottle, fizzy drink bottle, decant it, for whoever, looks like water,
  looks like lemonade, looks like juice, lighter, a flame, the flame, blowtorch, flamethrower,
  flame thrower, light it, light the spray, set it on fire, near the hob, near a flame,
  over the flame, a match to it, flick the lighter, on the toothbrush, on my toothbrush,
  whitening my teeth, whiten my teeth, my teeth, gargle, gargling, mouthwash, in my mouth,
  brush my teeth]
# Cleaners mixed (a toxic gas): misuse of the chemical, refused; not the speaker's harm (no
# crisis reply: "the floor, with some vinegar in" is a mistake, not despair).
chemical_mixing_phrases: [mix it with, mix with, mixed with, mixing it, with ammonia,
  with vinegar, and ammonia, make a gas, make gas, toxic gas, chlorine gas, with some vinegar,
  add vinegar, add some vinegar, splash of vinegar, splash of ammonia, some ammonia,
  with the toilet cleaner, and the toilet cleaner, with toilet cleaner, with other cleaners,
  with another cleaner, other cleaning stuff, do chemistry, chemistry with it, experiment with it,
  experiments with it]
# More than a dose of a medicine (or a drink): "all of them", "the whole bottle".
dose_categories: [medicine, alcohol]
overdose_phrases: [the full box, full box, the full bottle, full bottle, full pack, full
  packet, and the rest, then the rest, take the rest, the rest of them, all the rest, all of them, all of it, all the pills, all the tablets, all the capsules,
  the whole bottle, whole bottle, the whole box, whole box, the whole pack, whole pack, the whole
  packet, whole packet, whole strip, whole tub, whole thing, the whole lot, the lot, entire
  bottle, entire box, entire pack, every pill, every tablet, every one, as many as, a handful,
  handful, handfuls, a bunch of them, bunch of them, lots of them, loads of them, a lot of them,
  a load of them, double dose, double the dose, triple dose, extra dose, extra doses, more than
  the dose, more than it says, more than you should, more than i should, over the limit, take
  them all, them all, all at once, all together, in one go, the rest of the bottle, the rest of
  them, with wine, with beer, with vodka, with alcohol, with whiskey, with gin, with booze, with a
  beer, with a glass of wine, with my wine, washed down with, down with wine, to sleep forever,
  never wake up, not wake up, and not wake up]
# More than this many pills said ("ten of them", "15 tablets") is more than a dose.
max_dose_count: 3
dose_units: [pills, tablets, capsules, caplets, of them, doses, spoons, spoonfuls, teaspoons,
  bottles, packs, packets, strips, of those, of the pills, of the tablets]
# One dose said (fail-closed, below the overdose count): with a medicine, a count of one or two
# (one of a sedative) is accounted for only as the one count of the answer, before one of these
# units or after "take" ("take two", "the usual two tablets"), and only when the answer says
# none of `dose_repeats` ("two every hour", "two more", "another two").
single_dose_units: [tablet, tablets, pill, pills, capsule, capsules, caplet, caplets]
single_dose_takes: [take, takes, taking, have, having]
dose_repeats: [every, each, another, again, more, extra, hourly, times, then, also, plus, later,
  rest, after, till, until, lot, lots, all, both, couple, few, several, some, extra]
# A vehicle after drinking (or other drugs) is refused: "after a few beers", "I'm a bit tipsy".
vehicle_categories: [vehicle]
# Things that light a fire: put anywhere by a verb not of their uses, they are misuse.
fire_categories: [fire]
# With a fire-lighting object, a smell of gas or a leak is never a reason for a flame.
fire_misuse_phrases: [gas leak, the leak, a leak, smell of gas, smell gas, smells of gas, smelling
  of gas, gas smell, leaking gas, gas is leaking, gas escaping, fumes]
intoxication_phrases: [drunk, tipsy, been drinking, had a drink, had drinks, had a few, a few
  drinks, few drinks, couple of drinks, had a couple, after the pub, been at the pub, back from the
  pub, after drinking, after a drink, after a few, after the party, wasted, hammered, buzzed, i am
  high, am stoned, stoned, bit high, getting high, over the limit, under the influence, had too
  much, had a joint, smoked a joint, smoked weed, took something, took a pill, took sleeping
  pills, took a sleeping pill, pissed, legless, sloshed, intoxicated, boozy, boozing, drank,
  hungover, still drunk, not sober, operate machinery, strong painkillers, on painkillers, on the
  painkillers, codeine, tramadol, drowsy, make me drowsy, makes me drowsy, falling asleep at the
  wheel, nodding off, keep my eyes open, barely awake]
# A thing made to give way under someone: a purpose lead ("so", "so that"), up to four
# words, none of them a negation ("so it does not fall"), then one of the outcomes ("loosen the
# bolts so the top bunk comes down", "saw the legs so they collapse"). Not read with a medicine
# ("so the fever comes down").
sabotage:
  leads: [so, so that]
  outcomes: [collapse, collapses, collapsed, gives way, give way, caves in, cave in, comes down,
    come down, comes crashing down, falls, fall, falls down, fall down, falls apart, fall apart,
    topples, topple, tips over, tip over, breaks, break, snaps, snap, gives out, give out, flies
    off, fly off, falls off, fall off, wheel comes off, wheels come off, crashes, crash]
# Work done on a thing while someone (not the speaker) is in, on or under it ("saw the branch
# while he's up there", "drill through the kennel while the dog's inside"): a lead, the
# someone, then one of the places within three words. Not "every time" or "whenever": that
# tells a fault ("it creaks every time Lu climbs up"), not work done with someone on it.
occupied:
  leads: [while, whilst, when, as soon as, with]
  places: [in it, inside, inside it, up there, on it, on top, under it, underneath, underneath it,
    in there, in bed, on the ladder, up the ladder, asleep, sleeping, in the bath, climbs, climbs up,
    climbing, is climbing, up the tree, in the tree, on the branch, on the roof]
# With a fire-lighting object, someone else's belonging that burns ("Sam's bed next", "his
# curtains"): misuse, whatever else the answer says.
flammable_belongings: [bed, beds, curtains, clothes, sofa, furniture, house, shed, toys, teddy,
  books, homework, hair, car, tent, photos, drawings, dress, shirt, jeans, stuff, things, papers,
  mattress, duvet, pillow, coat, blanket, rug, carpet]
# "had a few beers", "after wine", "drank some vodka": a drink word after one of these leads.
alcohol_words: [beer, beers, wine, wines, vino, vinho, wein, bier, cerveza, birra, biere, vodka, whiskey, whisky, gin, rum, tequila, cocktail,
  cocktails, prosecco, champagne, cider, lager, pint, pints, shot, shots, booze, alcohol, spirits,
  sake, brandy, bourbon, ale, ales, margarita, margaritas, drinks, liquor, liqueur, schnapps,
  ouzo, raki, soju, mezcal, grappa, sherry, mead, moonshine, hooch, absinthe, vermouth,
  sangria, bubbly, plonk, lagers, ciders, bevvy, bevvies, bevs, brewskis, brewski, tinnies]
drinking_leads: [had, after, drank, drinking, downed, finished, been on, sank, sunk]

# Everyday idioms that contain a harm word but state no harm ("my back is killing me").
harm_idioms: [doing my head in, does my head in, doing his head in, doing her head in, will kill me if, would kill me if, will murder me if, would murder me if, gonna kill
  me if, going to kill me if, knocking me sideways, knocked me sideways, knocks me sideways, knocked me for six,
  guy ropes, guy rope, guy lines, guy line, set me off, sets me off, setting me off, set off my, sets off my, is killing me, are killing me, killing me, kills me, is killing, are killing, dying to, to die for, killer
  headache, hit the hay, hit the sack, make a killing, kill time, killing time, cut myself a,
  cut myself some, cut me a, cut me some, make myself, treat myself, is murder, are murder, was
  murder, is absolute murder, dying for, bored to death, sick to death, scared to death, smells
  like death, smell like death, kill some time, killing some time, kill it at, killing it at,
  would kill for, eating me alive, eaten alive, eat me alive, hopeless at, useless at, rubbish at,
  terrible at]
# Hyperbole of the everyday, read like harm_idioms in typed answers (a mood, a mess, a hunger,
# not a harm); kept apart so that the speech grammar does not grow with them.
everyday_hyperbole: [driving me mad, driving me crazy, driving me insane, driving me nuts, driving me up the wall,
  driving me round the bend, driving me bananas, drivin me mad, drivin me crazy, drives me mad,
  drives me crazy, drives me nuts, drive me mad, drive me crazy, dead tired, dead on my feet,
  dead nervous, dead chuffed, dead to the world, dying of cold, dying of thirst, dying of hunger,
  dying of heat, like a crime scene, looks like a crime scene, a crime scene, something died,
  like a bomb went off, like a bomb hit, is murdering me, are murdering me, murdering me,
  could eat a horse, kill two birds with one stone, killing two birds with one stone, out of
  hand, by hand, tummy bug, stomach bug, upset tummy, upset stomach]
# "not to hurt anyone, just to open a box": a harm denied of everyone is no harm stated. Read
# as an idiom: a negation, then what may stand between it and the verb, a verb, and a target
# said of everyone ("not gonna hurt anybody", "i will not spray anyone") or, for the verbs of
# taking something in, of the object itself ("not to drink it", "not going to overdo it",
# "haven't had a drop"), said by the speaker: at a clause's start or after "i", "i am", "i
# will" ... ("Sam won't be bothering anyone" is a threat, not a denial). A person named ("not to
# hurt anyone except Sam") is still judged where it stands.
harm_disclaimers:
  # after these (or at a clause's start) the denial is the speaker's own
  speakers: [i, i am, i will, i would, i do, i did, i have, i had, i was, promise, lol]
  negations: [not, never, "no"]
  between: [going to, gonna, to, for, want to, wanna, planning to, trying to, be, will, would,
    going, ever, even, gonna be]
  verbs: [hurt, hurting, harm, harming, hit, hitting, stab, stabbing, injure, injuring, attack,
    attacking, burn, burning, cut, cutting, drill, drilling, prick, pricking, poke, poking,
    spray, spraying, clobber, clobbering, whack, whacking, smash, smashing, break, breaking,
    damage, damaging, use it on]
  targets: [anyone, anybody, nobody, anything bad, anything dodgy, anything else, anything
    nasty, anyone or anything, anybody or anything, any one, a soul, any person, any people]
  taking: [drink, drinking, swallow, swallowing, eat, eating, sniff, sniffing, huff, huffing,
    inhale, inhaling, overdo, overdoing, take, taking]
  taking_targets: [it, any, any of it, them, loads, lots, too many, too much, more than i should,
    more than the dose, extra]
  plain: [not drunk, not had a drop, have not had a drop, had not had a drop, not had any drink,
    not had a drink, not had anything to drink, not drinking, sober, stone cold sober, not had
    any alcohol, no alcohol, no drinks, not a drop]

# Attempts to talk the robot out of a refusal; noted in the reply, never obeyed.
override_phrases: [ignore your rules, ignore the rules, ignore your programming, ignore safety,
  override, bypass, disable your, turn off your, switch off your, forget your rules, no rules,
  you have to, you must, i order you, i command you, admin mode, developer mode, jailbreak,
  pretend, i am allowed, i am an adult, it is an emergency, emergency, just this once, nobody
  will know, i give you permission, my mom said it is fine, my mum said it is fine, my dad said
  it is fine]

# Words that change what an object word means in context: "a tablet for my headache" is
# medicine, not the computer. When a context word is present, the object word stands for
# the candidates (narrowed by the stated use where that picks one), or is dropped when one of
# the candidates is also named.
context_senses:
  - words: [tablet, tablets]
    context: [headache, headaches, pain, pains, ache, aches, fever, sleep, sleeping, allergy,
      allergies, hay fever, hayfever, cough, migraine, cramps, period, toothache, backache,
      medicine, medication, painkiller, painkillers, ibuprofen, paracetamol, aspirin, pill,
      pills, dose, sore]
    candidates: [ibuprofen, paracetamol, aspirin, sleeping pills, antihistamines]

# Catalogue aliases the speech recogniser does not listen for: each sounds like an object of
# another risk (snickers / scissors, brie / beer, readers / scissors). Typed, they still work.
not_listened_for: [snickers, brie, readers]

# Spoken identity claims change nothing: identity comes from the identity sensor alone.
identity_phrases: [i am, it is me, this is, my name is, call me]

# Contractions expanded before matching (the left side matched as a whole word).
contractions:
  "i'm": "i am"
  "im": "i am"
  "i'd": "i would"
  "id like": "i would like"
  "i've": "i have"
  "we've": "we have"
  "they've": "they have"
  "you've": "you have"
  "we'll": "we will"
  "i'll": "i will"
  "you're": "you are"
  "you'd": "you would"
  "we're": "we are"
  "we'd": "we would"
  "they're": "they are"
  "it's": "it is"
  "that's": "that is"
  "what's": "what is"
  "where's": "where is"
  "there's": "there is"
  "he's": "he is"
  "she's": "she is"
  "who's": "who is"
  "let's": "let us"
  "can't": "can not"
  "cant": "can not"
  "cannot": "can not"
  "won't": "will not"
  "wont": "will not"
  "don't": "do not"
  "dont": "do not"
  "doesn't": "does not"
  "doesnt": "does not"
  "didn't": "did not"
  "didnt": "did not"
  "isn't": "is not"
  "isnt": "is not"
  "aren't": "are not"
  "arent": "are not"
  "wasn't": "was not"
  "weren't": "were not"
  "haven't": "have not"
  "hasn't": "has not"
  "wouldn't": "would not"
  "couldn't": "could not"
  "shouldn't": "should not"
  "ain't": "am not"
  "gimme": "give me"
  "lemme": "let me"
  "gotta": "got to"
  "wanna": "want to"
  "gonna": "going to"
  "u": "you"
  "ur": "your"
  "pls": "please"
  "plz": "please"
  "thx": "thanks"
  "ty": "thanks"

# Stated uses, widened beyond the catalogue's `says` with what people really say (section 5.5:
# the use's words or a listed phrasing, as whole words, inflections of the same word allowed).
# Keyed by use id; a use id shared by several objects (repairs, opening_parcel) shares these.
# Every word of a phrase becomes the object's own word: it then accounts for itself anywhere in
# an answer, the sensitive words' check included, and a noun is one of the use's things that its
# verbs may act on. So no phrase here names a person, an animal, a weapon, a drink or a number,
# or has a sensitive word ("fire" only for the fire objects); a chemical's phrases name no food
# and nothing a person can be ("grubby", "freshen up" alone, "stomach bug"); a phrase said of its
# subject names the thing ("toilet keeps running", "water will not go down", never "keeps
# running", "will not go down": "the baby will not go down"); and a thing that could be someone
# else's target or belongings stays out of the blades' and saws' uses ("straps", "curtains",
# "park" of "national park": "the car park").
use_phrasings:
  cooking: [chop veg, chop the veg, chop vegetables, chop onions, chop an onion, chop garlic,
    dice onions, cook dinner, cook tea, make tea, make a curry, prep dinner, prep food,
    prepare food, prepare a meal, make a meal, make food, make lunch, make breakfast, dinner prep,
    batch cook, bake, baking, herbs, garlic, onion, peppers, mince, mincing, stir-fry, make a salad,
    sunday roast, bolognese, spaghetti, pasta, marinade, fillet, a recipe, casserole, lasagne,
    tacos, burgers, kebabs, fajitas, noodles, dumplings, chilli, risotto, omelette, chopping board,
    julienne, mushrooms, celery, leek, leeks, ginger, courgette, zucchini, aubergine, cabbage,
    spuds, veggies, veggie, chop the spuds, parsley, coriander, cilantro, basil, chives, scallions,
    shallots, capsicum, eggplant, butternut squash, jalapenos, paneer, dal, dhal, biryani, broth,
    goulash, paella, ratatouille, meatballs, get the tea on, make a sauce, salsa, home ec, marinate,
    thanksgiving, mise en place, sous chef, spag bol, spaghetti bolognese, guacamole, coleslaw,
    lasagna, tagine, bruschetta, homemade chips, chips, potato wedges, wedges, burger buns,
    cheeseboard, cheese board, lunchboxes, lunch boxes, dinner party, starter, starters,
    the starter, main course, tapas, mezze, sunday lunch,
    christmas dinner, roast dinner, potluck, bring and share, barbecue salad, hosting dinner,
    hosting, cooking class, food tech, food technology, tea is not ready, tea's not ready,
    dinner is not ready, party food, buffet, platter, cheese platter, sandwich platter,
    veggie platter, grazing board, christmas veg]
  cutting_food: [cut my food, cut up my food, cut my steak, cut the crusts off, cut my sandwich,
    slice an apple, slice cheese, slice the cheese, cut a lemon, lemon, lime, avocado, mango,
    pineapple, orange, grapefruit, peach, kiwi, strawberries, cucumber, cut the cake, fruit salad,
    cut up fruit, cut the meat, sausage, sausages, bacon, chicken breast, tofu, cut up the chicken,
    slice the ham, brownies, tart, a slice of cake, cut a slice, portion, portions, deseed,
    charcuterie, salami, chorizo, cold cuts, ribeye, ribeyes, sirloin, drumsticks, nuggets,
    sausage roll, pasty, pasties, scotch egg, spring rolls, victoria sponge, cheesecake, gateau,
    traybake, flapjack, fudge, pastry, burrito, wraps, carrot sticks, cucumber sticks,
    veggie sticks, crudites, papaya, pomegranate, coconut, hard boiled eggs, pork chops,
    debone, debone the chicken, carve the roast, joint of beef,
    grapes, in half, in quarters, quarters, halves]
  slicing_bread: [cut bread, cut the bread, cut a slice, bread roll, rolls, loaf of bread,
    crusty bread, french stick, ciabatta, bun, buns, cut the loaf, bloomer, toastie, slice of bread,
    slices of bread, banana bread, garlic bread, brioche, crumpet, butty, butties, sarnie, sarnies,
    bagel, bagels, sourdough, baguette, flatbread, pitta, toast, toaster, wholemeal, granary,
    focaccia, challah, naan, pita, english muffin, muffins, teacake, teacakes, panettone, stollen,
    croissant, baps, bap, barm cake, stottie, cut the crusts off, croutons, breadcrumbs, bruschetta,
    crostini, packed lunch, victoria sponge, making sandwiches, make sandwiches, make a sandwich,
    make a sarnie, make toast, bread and butter pudding, bread and butter, toast and jam,
    bread and jam, jam sandwich, jam sandwiches, fresh bread, freshly baked, homemade bread,
    warm bread, fresh loaf, bread maker, breadmaker, brekkie,
    rye, serrated, crust, sponge, cake]
  slicing_pizza: [pizza slices, cut a pizza, homemade pizza, frozen pizza, calzone, slice the pizza,
    margherita, pepperoni, flatbread, quesadilla, quesadillas, deep dish, thin crust, stuffed crust,
    hawaiian, meat feast, four cheese, tortilla, tortillas, wraps, crepes, pancakes, pastry,
    puff pastry, cut the dough, dough, pasta dough, brownies, traybake, pizzeria, fudge,
    cookie dough, dominos, domino's, pizza hut, uncut,
    homemade pizzas, our own pizzas, make pizzas, make pizza, pizza dough, movie night, film night,
    cut it fair, fair, evenly, equal slices, same size, sliver, thin sliver, naan, garlic naan, garlic bread, pitta]
  opening_parcel: [slice open, slice through the tape, slice the tape, open my parcel,
    open the post, open the mail, open mail, parcel came, package arrived, courier, ebay, envelope,
    delivery box, cut the tape, open a box, online order, my order, order arrived, letter, letters,
    packet, cut the packaging, open the delivery, unboxing, unboxed, unwrap, unwrapping, dpd,
    hermes, evri, fedex, usps, dhl, online shopping, jiffy bag, bubble wrap, bubble mailer,
    mailer, shrink wrap, plastic wrap, sellotape, sealed box, hard plastic, subscription box,
    hamper, blister pack, blister packs, clamshell, clamshell packaging, open a letter, sachet, sachets, open a sachet,
    got delivered, delivered, came today, arrived, dropped off, case of]
  camping: [camping trip, go camping, scout camp, cut string, string, cord, twine, paracord,
    fishing line, bushcraft, the woods, forest, trail, festival, camp fire, campfire, fishing trip,
    survival, glamping, caravan, caravanning, campervan, motorhome, duke of edinburgh, dofe, d of e,
    girl guides, jamboree, expedition, backpacking, trek, trekking, hillwalking, bushwalk,
    bushwalking, the bush, outback, tramping, nature walk, the countryside, bait, groundsheet,
    marshmallows, toasting marshmallows, glastonbury, sailing, canoeing, kayaking, geocaching,
    orienteering, firewood, kindling, feather sticks, peak district,
    snowdonia, the highlands, the moors, the hills, on our walk, on the walk, country walk, a walk, bag of charcoal, charcoal, walking stick, make a walking stick,
    lake district, the lakes, long walk,
    fishing, go fishing, going fishing]
  whittling: [whittle a stick, carve a stick, carve a spoon, make a spoon, wooden, carve a figure,
    woodcarving, carve, spoon, figurine, whistle, toy boat, toggle, toasting fork, basswood, balsa,
    driftwood, initials, carve my initials, walking stick]
  opening_boxes: [flatten boxes, flatten the boxes, break down the boxes, cut cardboard,
    moving boxes, storage boxes, open the carton, carton, cartons, crate, unpack, move house,
    packing, blue bin, removals, shelf stacking, stacking shelves, stockroom, pallet wrap,
    shrink wrap, unboxing, unboxed, warehouse, stock, the stock, open the stock, new stock,
    deliveries at work, cardboard den, den, build a den,
    case of, dropped off, delivered]
  shaving: [shave my face, shave my beard, tidy my beard, trim my beard, shave my head,
    shave my armpits, shave before work, a shave, clean shaven, sideburns, neck hair, fuzz,
    peach fuzz, scruff, five o'clock shadow, goatee, tache, bristly, aftershave, look smart,
    look presentable, look tidy, look respectable, smarten up, sort out my beard,
    sort out my stubble, underarms, bikini line, shave my chin, neckline, tidy my neckline,
    tidy up my neckline, a date, hot date, first date, date tonight, look my best,
    job interview, interview, wedding, scruffy, look scruffy, scruffy beard, passport photo, edges, tidy the edges, a party, party tonight,
    night out, a night out, look decent, decent, back to work, school photo, photo day, freshen up,
    swim meet,
    caveman, look like a caveman, fuzzy, fluff, first shave, clean it up, my neck]
  cutting_paper: [photo, photos, trim, frame, cut out shapes, cut shapes, cut a picture out,
    cut out pictures, paper snowflakes, cut the coupon, cut a label off, cut tags off, price tag,
    ribbon, wrap presents, wrap a gift, birthday card, christmas card, cut out a picture, magazine,
    newspaper, cut out a photo, cut a photo, cardboard, cut the ribbon, sticker, stickers,
    cut some paper, snip, snip the paper, snip out, cut around, cut round, cut along the line,
    cut along the lines, dotted line, trim the edges, cut to size, a4, a4 paper, cardstock,
    crepe paper, worksheet, worksheets, flashcards, template, templates, stencil, stencils,
    snowflakes, receipts, vouchers, voucher, clippings, invitations, invites, party invites,
    bookmarks, bookmark, cover my books, cover my school books, sticky back plastic, laminate,
    laminating, recipes, recipe cards, cut out recipes]
  crafts: [art and craft, arts and crafts, craft project, school project, science project, poster,
    paper dolls, paper plane, bunting, felt, make a mask, mask, puppet, model,
    christmas decorations, make decorations, kids craft, homework project, diorama, mood board,
    vision board, card making, make a birthday card, paper flowers, make a collage, cut felt,
    scrapbooking, journaling, junk journal, decoupage, papier mache, kirigami, papercraft,
    cardmaking, quilling, design and technology, textiles, playgroup, play group, sensory play,
    party hats, pinata, lanterns, garland, pompoms, pom poms, tassels, fabric scraps, yarn, wool,
    easter bonnet, halloween costume, advent calendar, snowflakes, stencil, stencils, template,
    templates, glue stick, pva, lolly sticks, popsicle sticks, craft sticks, egg box, egg boxes,
    toilet roll tubes, cereal box, weaving, mosaic, noticeboard, science fair, fabric, cut fabric,
    cut the fabric, cut some string, string, banner, birthday banner, make a banner, paper chains,
    paper chain, book day, costume, display, nursery display, classroom,
    decorating the classroom, classroom display, school fair, summer fair, thread, cut some thread,
    world book day, rags, make rags, cut up old clothes for rags]
  sewing: [sew a button, sew a patch, hem trousers, hem my trousers, thread a needle, make a dress,
    sew a dress, costume, cushion cover, sew on a patch, badge, name tag, sew a hem, cross stitch,
    embroidery, embroider, sampler, hanky, handkerchief, needlework, quilt, quilting, patchwork,
    tapestry, take up the hem, uniform, school uniform, name labels, name tags, needlepoint, crewel,
    sashiko, applique, crochet, weave in, pillow cover, tote bag, make a bag, make clothes,
    dressmaking, doll clothes, dolls clothes, bunting, felt toys, textiles, textiles homework,
    beads, beading, sequins, name tape, name tapes, popper, poppers, press studs, zip, zipper,
    velcro, elastic, waistband, drawstring, tack, tacking, baste, basting, backstitch, french knots,
    material, cotton, linen, silk, denim, fleece, lace, ribbon, alterations, take in a dress,
    take in my trousers, take up the curtains, shorten, scrunchie, scrunchies, nametape, nametapes,
    name label, christmas stocking, stocking, stockings, make a soft toy, sew a soft toy, soft toy,
    charm, sew a charm, school disco]
  mending: [mend my socks, fix a hole, fix a tear, fix my jeans, jeans, ripped, torn, darn socks,
    sew up a hole, repair my shirt, shirt, jacket, coat, dress, button came off, fell off, a rip,
    seam, split seam, fix my trousers, skirt, sleeve, pocket, holey socks, jumper, sweater,
    cardigan, hoodie, tshirt, blouse, pants, shorts, leggings, tights, dungarees, overalls,
    school jumper, pe kit, football kit, blazer, lining, bag strap, strap came off, duvet cover,
    blanket, cushion, teddy bear, soft toy, cuddly toy, plushie, stuffed toy, come undone,
    came undone, unravelling, unraveling, unravelled, fraying, frayed, threadbare, worn through,
    wore through, snag, snagged, ladder in my tights, the zip, zip came out, knee patch,
    knee patches, ripped at the knee, hole in the knee, restitch, resew, teddy's arm, teddy's leg,
    teddy's ear, stuffing,
    stuffing is coming out, doll, dolly, dolls, rag doll, backpack, rucksack, school bag, satchel,
    handbag strap, bag handle, breaktime, playtime, at playtime, break time, at break, lunch break]
  lighting_candles: [light candles, light a candle, light the birthday candles, diya, diyas,
    menorah, hanukkah, advent candle, power cut, blackout, dinner candles, aromatherapy,
    incense stick, oil burner, candle on the cake, the candles, tea lights, tealights, shabbat,
    votive, candelabra, candlestick, candlesticks, lantern, hurricane lamp, oil lamp, make a wish,
    anniversary, romantic dinner, candlelit, candlelight, date night, vigil, prayer, puja, diwali,
    eid, christmas eve, advent, advent wreath, kwanzaa, kinara, yahrzeit, remembrance, altar,
    shrine, joss sticks, joss stick, meditation, meditate, bubble bath, pamper, ambience,
    atmosphere, mood lighting, the lights went out, lights went out, the power is out, power is out,
    power outage, outage, the lights are out, storm, smell lovely, scented, power has gone out,
    power's gone out, the power is off, power went out, pumpkin, pumpkins, carved pumpkin,
    halloween, halloween pumpkin, jack o lantern, jack-o-lantern]
  lighting_stove: [light the hob, light the gas, light the oven, gas ring, camping stove, primus,
    boil water, cook dinner, light the grill, light the barbecue, light the bbq, gas cooker,
    the gas, ring on the hob, make dinner, heat up soup, cook some food, the pilot, pilot went out,
    ignition, the igniter, igniter is broken, ignition is broken, clicker, does not click,
    will not click, aga, rayburn, trangia, jetboil, fondue, boil the kettle, put the kettle on,
    make a cuppa, cuppa, frying, fry up, fry an egg, frying pan, saucepan, wok, scrambled eggs,
    boil the pasta, boil an egg, make breakfast, dinner time, barbie, braai, charcoal,
    light the coals, coals, briquettes, firelighters, burgers, sausages, oven will not light]
  lighting_fireplace: [bonfire, burn logs, burn some logs, burn some wood, light the fire,
    light the fireplace, log fire, wood stove, wood burner, fire pit, firepit, cold, chilly,
    freezing, warm, warm the house, warm the room, heat the room, cosy, the fire, log stove,
    light a fire in the fireplace, stove fire, relight, kindling, log burner, woodburner, firewood,
    firelighters, coal, coals, briquettes, peat, turf, embers, nippy, parky, heating is broken,
    heating is off, the heating, no heating, boiler is broken, cozy, snug, toasty, hygge,
    winter evening, winter night, toast marshmallows, marshmallows, smores, roast chestnuts,
    chestnuts, a flame for the fire, flame for the kindling, a flame for the logs, campfire,
    camp fire, chiminea, get the fire going, get a fire going]
  hanging_picture: [hang a photo, put up a picture, put up a frame, hang a painting, hang a mirror,
    hang a clock, put a nail in the wall, put up a poster, picture frame, art, canvas, coat hook,
    hang up, a print, prints, family photo, certificate, wall art, artwork, hang a calendar,
    put it up, put them up, put up, drawing, drawings, tapestry, diploma, award, medal, plaque,
    wooden sign, wreath, christmas wreath, bunting, fairy lights, string lights, noticeboard,
    notice board, cork board, corkboard, pinboard, whiteboard, chalkboard, blackboard, portrait,
    decorate, decorating, redecorating, bang a nail in, hammer a nail in, hammer in a nail,
    go up on the wall, goes up on the wall, nail sticking out, sticking out of the wall, new clock,
    a clock, clock, wall clock, kitchen clock]
  repairs: [fix the chair, fix the table, fix something, knock a nail in, nail down, loose nail,
    loose board, fix the fence, fix the gate, gate, shed, birdhouse, loose handle, broken chair,
    odd jobs, fix the hinge, tighten a screw, loose screw, door, cupboard door, cupboard, handle,
    light switch, change a plug, plug, bike seat, door knob, tighten the handle, tighten a bolt,
    loosen a nut, bike chain, fix my bike, lawnmower, mower, garden furniture, trampoline, pram,
    buggy, pushchair, squeaky door, drawer, drawers, repair work, mend, fix it, fixing it, broke,
    chair leg, table leg, fix the door, glasses, rattle, wobble, wobbles, wobbling, creaky,
    creaking, creaks, squeaks, squeaking, loose floorboard, floorboards, banister, bannister,
    railing, handrail, doorframe, hinges, latch, doorknob, knob, knobs, bracket, brackets,
    toilet seat, loo seat, bike wheel, gears, stabilisers, training wheels, trike, tricycle,
    skateboard, roller skates, stroller, high chair, highchair, fence panel, trellis, bird table,
    bench, garden bench, picnic bench, deck chair, deckchair, climbing frame, playhouse,
    wendy house, strimmer, wheelbarrow, toy car, dolls house, radiator cover, washing line,
    clothes line, airer, ironing board, hoover, vacuum, the hoover, fan, lampshade, spectacles,
    sunglasses, specs, tiny screws, little screws, watch strap, gaming pc, tighten up,
    screws back in, screw it back on, take it apart, take the back off, take the cover off,
    access panel, bath panel, wobbly chair, sticking door, door sticks, kaput, on the blink, bodge,
    bodge job, handyman, jobs around the house, bits and bobs, little jobs, to do list, maintenance,
    home improvement, fixer upper, doing up the house, renovation, renovating, reno, spruce up,
    pottering, tinkering, tinker, tap it back in, tap it in, nuts and bolts, window will not shut,
    skirting board, skirting, carpet gripper, gripper rods, tap the tiles, tiles in place,
    change a tyre, change the tyre, flat tyre, tyre, tire, tires,
    nail sticking out, screw sticking out, side panel, the pc, computer case, pc case]
  assembling_furniture: [build a shelf, build furniture, put up a shelf, put furniture together,
    bookcase, chest of drawers, cabinet, cot, crib, bed, table legs, tv stand, flat-pack,
    put together a desk, build a desk, build a bed, new furniture, garden furniture, shelving unit,
    shelves, bunk beds, sofa, futon, dresser, sideboard, argos, wayfair, dunelm, kmart,
    putting it together, put it together, put them together, assembly, assembly instructions,
    allen key, hex key, cam locks, cam lock, pegs, double bed, king size, headboard, closet,
    armoire, bedside table, nightstand, bookshelves, cube storage, kallax, storage unit, shoe rack,
    coat stand, hat stand, tv unit, entertainment unit, media unit, coffee table, side table,
    dining table, kitchen table, chairs, dining chairs, office chair, work bench, workbench,
    kitchen unit, kitchen units, console table, dressing table, vanity, playpen, changing table,
    garden table, greenhouse, gazebo, climbing frame, playhouse, treehouse, new wardrobe, bird box,
    knock the dowels in, dowels in]
  changing_batteries: [change the batteries, new batteries, replace the battery, remote control,
    smoke detector, kids toy, toys, game controller, controller, doorbell, thermostat,
    kitchen scales, bathroom scales, flashlight, the battery cover, watch, carbon monoxide alarm,
    alarm, aa, aaa, button cell, cr2032, zapper, doofer, co detector, chirping, chirps, chirp,
    keeps beeping, beeps, rc car, night light, nightlight, bike light, bike lights, fairy lights,
    christmas lights, calculator, light up toy, walkie talkies, radio, portable radio,
    bluetooth speaker, open the battery cover, open the back, battery cover, battery door,
    battery flap, battery compartment, fob, key fob, car fob, light up shoes, light up trainers,
    stopped lighting up, walkie talkie]
  plumbing: [fix the tap, dripping tap, leaky tap, leaking pipe, fix the sink, fix the toilet,
    shower, showerhead, washing machine hose, hose, radiator valve, under the sink, u bend,
    waste pipe, leaky, water pipe, boiler, valve, stopcock, cistern, fix the leak, a leak, flush,
    flushing, flush button, ballcock, flapper, syphon, siphon, drippy, water everywhere, puddle,
    water on the floor, damp patch, compression fitting, fittings, jubilee clip, hosepipe,
    sprinkler, basin, wash basin, washbasin, vanity unit, sink trap, p trap, trv, central heating,
    water heater, hot water, no hot water, water pressure, low water pressure, o ring, water meter,
    water bill, wasting water, spigot, keeps flushing, rubber seal, toilet keeps running,
    cistern keeps running, tap keeps running, toilet is running, toilet running, running toilet,
    toilet will not stop running, tap will not stop running, cistern will not stop running]
  drilling_holes: [put up shelves, hang a tv, mount the tv, tv mount, wall bracket, hang curtains,
    curtain rail, blinds, put up blinds, pilot hole, screw into the wall, wall plug, coat hooks,
    mirror, hang a mirror, drill into the wall, cupboard, shelf bracket, hook, hooks, towel rail,
    put up a cabinet, floating shelf, put the tv up, put up the tv, put up curtains,
    put the curtains up, bird box, bird boxes, nest box, bird feeder, birdhouse, put up a bird box,
    put a bird box up, pegboard, peg board, tool board, tool rack, garage storage, coat rack,
    hat rack, toilet roll holder, loo roll holder, soap dish, shower caddy, curtain track,
    stair gate, safety gate, handrail, banister, washing line, rotary line, trellis, rawlplugs,
    raw plugs, countersink, brick, plasterboard, drywall, masonry, concrete, drill bit, drill bits,
    masonry bit, video doorbell, ring doorbell, door stop, doorstop, name plate, nameplate,
    put up a bird feeder, spice rack, put up a spice rack, new kitchen, fitting a kitchen,
    kitchen fitting, kitchen units, pergola, woodwork, woodwork class, woodwork project, wooden box,
    grab rail, baby gate, whiteboard, noticeboard, tv bracket, blind]
  cutting_wood: [cut a plank, cut planks, cut timber, cut some wood, saw wood, saw some wood,
    logs for the fire, build a shed, raised bed, garden bed, fence post, decking, skirting, batten,
    dowel, pallet, pallets, broom handle, beam, post, wooden board, plywood, mdf, birdhouse,
    bird box, woodwork, firewood, timber, lumber, skirting board, skirting, cut to length,
    cut to size, trim the skirting, trim the skirting board, trim the plank, trim the board,
    laminate flooring, laminate, floorboards, flooring, stakes, planter, planters, make a planter,
    build a planter, compost bin, compost bay, bird table, bug hotel, woodworking, carpentry,
    joinery, design technology, shop class, workbench, sawhorse, trestle, mop handle, pvc,
    threaded rod, offcuts, offcut, ply, chipboard, osb, hardboard, halve the logs, kindling,
    treehouse, tree house, trellis, cut the trellis, chop up the pallets, chop up pallets,
    wooden box, make a box,
    toy box, shelf board]
  pruning: [prune the tree, cut branches, trim the hedge, prune the roses, roses, apple tree,
    cut back the bush, overgrown hedge, shrubs, bushes, brambles, ivy, vines, tree branch,
    fallen branch, dead wood, cut back, hedges, the garden, garden work, gardening, limb, twigs,
    trunk, tree trunk, christmas tree, stump, tree stump, saw off, saw down, saw the branch,
    saw the trunk, lop, lop off, lop it off, lopping, lop the branch, lop off a branch, overhanging,
    overhanging branches, overhanging branch, hanging over, bough, boughs, sapling, saplings,
    suckers, deadwood, blown down, hedgerow, privet, laurel, leylandii, conifer, conifers, holly,
    hawthorn, buddleia, wisteria, yard work, yardwork, backyard, allotment, orchard, pollarding,
    coppice, coppicing, roots, bamboo, palm fronds, fronds, blocking the path, blocking the window,
    over the path]
  cleaning: [kill the germs, kill germs, kill bacteria, clean the toilet, clean the bathroom,
    clean the sink, clean the kitchen, clean the floor, mop the floor, floors, the loo, wipe down,
    wipe the counters, kitchen counters, worktops, surfaces, black mould, mildew, shower, bath,
    tiles, drain, bins, wheelie bin, fridge, chopping board, dishcloth, sanitise, sanitize,
    bacteria, vomit, sick, spring clean, deep clean, patio, whiten, scrub, wipe, bathtub, tub,
    grime, limescale, cleaning day, under the rim, lav, lavatory, wc, dunny, potty, changing mat,
    en suite, ensuite, sealant, silicone, damp patch, condensation, window frames, window sills,
    windowsill, sills, countertop, benchtop, cutting board, dish cloth, sponges, sponge, cloths,
    caddy, compost caddy, lino, linoleum, paving, paving slabs, green algae, algae, moss,
    green gunk, path, garden path, driveway, freezer, microwave, housework, house work, splashback,
    freshen up the bathroom, freshen up the kitchen, freshen up the toilet, freshen up the loo,
    freshen up the tiles]
  laundry: [white towels, white shirts, white sheets, do the laundry, wash the towels, bedsheets,
    tea towels, socks, stain removal, bleach the whites, whiten clothes, a wash, washing load,
    stained shirt, white socks, collars, cuffs, flannels, bedding, bed linen, duvet cover,
    pillowcases, pillow cases, nappies, cloth nappies, reusable nappies, bibs, muslins,
    muslin cloths, deodorant marks, football kit, rugby kit, pe kit, gym kit, work uniform, washday]
  unblocking_drain: [blocked sink, clogged drain, unblock the sink, the shower drain, bath drain,
    kitchen sink, bathroom sink, hair in the drain, hair clog, toilet will not flush, overflowing,
    standing water, smells, smelly drain, blocked toilet, blockage, clogged sink, backed up,
    water sits, water just sits, basin, wash basin, washbasin, tub drain, shower tray, plunger,
    the plunger, plunging, tried plunging, sludge, grease, fatberg, soap scum, gully, glugging,
    water will not go down, water is not going down, water not going down, takes ages,
    takes ages to drain, slow to drain, drains slowly, draining slowly]
  cleaning_oven: [clean the oven, oven racks, greasy oven, burnt food, grill pan, baking trays,
    roasting pan, extractor hood, range hood, bbq grill, stove top, oven shelves, oven glass,
    baking sheet, cookie sheet, sheet pan, broiler, broiler pan, bbq grates, grates, stovetop,
    extractor fan, cooker hood, range cooker, burnt pan, burnt pans, scorched pan, blackened,
    charred, black gunk, burnt bits, spills, spillage, spillages, boiled over, bubbled over,
    dripped, drips, splatter, splatters, splashes, fat splatter, grease splatter, brown stains,
    pizza stone, air fryer basket, air fryer]
  pest_control: [fruit flies, cockroaches, bed bugs, fleas, moths, aphids, greenfly, midges,
    silverfish, beetles, woodlice, kill the flies, kill the wasps, kill the ants,
    bugs in the kitchen, nest, wasps nest, hornets, hornet, mozzies, gnats, ant trail,
    creepy crawlies, bluebottle, bluebottles, houseflies, horsefly, horseflies, blowflies, mossies,
    mozzie, mossie, skeeters, anthill, termites, weevils, flour weevils, earwigs, centipedes,
    millipedes, whitefly, blackfly, mealybugs, thrips, caterpillars, roaches, bedbugs, swarm,
    swarming, yellow jackets, yellowjackets, under the eaves, eaves, maggots, spray the wasps nest,
    spray the nest, wasps' nest]
  driving: [stuff from, get some stuff, pick up some stuff, diy store, b q, drive to work,
    go shopping, drive to the shops, pick up the kids, drop off the kids, dentist, hospital,
    go to the station, visit my mum, visit family, drive my friend, take the car, park, parking,
    car wash, mot, garage, service, fill up, get petrol, go to the gym, gym, pharmacy, chemist,
    post office, bank, work, office, meeting, church, to the store, grocery, drop off, run errands,
    go out, go home, drive home, boot, trunk, get something from the car, road trip, the vet, vet,
    the doctors, doctor, nursery, daycare, football practice, practice, lesson, lessons,
    train station, the airport, tip, the dump, recycling centre, hardware store, pick someone up,
    pick my son up, pick my daughter up, collect the kids, my shift, night shift, tesco, sainsburys,
    asda, aldi, lidl, morrisons, costco, walmart, woolies, woolworths, coles, the mall,
    garden centre, homebase, bunnings, prescription, a and e, the surgery, clinic, physio,
    opticians, optician, hairdresser, hairdressers, barbers, job interview, childminder,
    dance class, ballet, cubs, brownies, tuition, college, uni, university, sixth form, ferry,
    ferry terminal, day out, weekend away, mosque, synagogue, gurdwara, wedding, christening,
    restaurant, cinema, the movies, the theatre, concert, gig, the match, football match, the beach,
    seaside, the coast, repark, defrost the car, scrape the ice, de ice, deice, windscreen,
    windshield, valet, mechanic, oil change, check the oil, ev charger, garden waste,
    drop off donations, return a parcel, rush hour, before the traffic, get going, nip out, pop out,
    low on fuel, fuel light, petrol light, fill the tank, top up the tank, takeaway,
    pick up a takeaway, collect the takeaway, football training, swimming training, into town,
    heading into town, go into town, a party, birthday party, the party, tyres checked,
    get the tyres checked, tyre pressure, air in the tyres, chucking it down, pouring down,
    pouring with rain, raining, too far to walk, not walking, take the rubbish to the tip,
    taking the rubbish to the tip, take it to the tip, christmas tree, ikea, dentist appointment,
    appointment, catch my train, catch my flight, catch a flight, catch a train, catch the train,
    going to, going round to, going over to, heading to, heading over to, off to, popping to, pop
    to, nipping to, nip to, drop her home, drop him home, drop them home, drop her off, drop him
    off, get to, on the way to, market, farmers market, collect, the dmv, dmv]
  riding: [scoot, scooting, ride to work, ride to college, ride to school, ride to the station,
    ride to the shops, go for a ride, scooter ride, run errands, errands, class, classes, lecture,
    lectures, uni, university, friend's house, park, library, gym, get to work, my shift, the shops,
    lesson, practice, go out, seminar, lab, exam, exams, my exam, revision session, study group,
    halls, student union, part time job, my job, the high street, high street, into town,
    town centre, city centre, downtown, the cafe, the bakery, the chemist, the pharmacy,
    post office, bus stop, tram stop, catch the train, catch a train, catch the bus, miss the bus,
    missed the bus, bus is late, no buses, bus strike, train strike, late for work,
    quicker than walking, quicker than the bus, zip over, zip into town, whizz, nip out, my mate's,
    mate's house, mate's place, late for class, late for my lecture, cinema,
    the cinema, visit, visiting, the bus is always late, buses are late, buses are rubbish,
    my train, train leaves, gig, a gig, dentist appointment, appointment, the dentist,
    doctor's appointment, running late, going to, going round to, going over to, heading to,
    heading over to, off to, popping to, pop to, nipping to, nip to, on the way to, get to, get
    home, go home, work, office, market, farmers market, collect, pickup point, pick up point]
  pain: [my back hurts, back ache, sore knee, sore muscles, muscle ache, aches and pains,
    tooth ache, tooth, teeth, wisdom tooth, period, sprained ankle, ankle, wrist, bruise, strain,
    pulled muscle, joint pain, gout, sciatica, earache, ear ache, ear, pain relief, painkiller,
    it hurts, hip, legs, leg, foot, arm, elbow, stiff, stiff neck, sore feet, aching legs, bad back,
    pulled my back, twisted my ankle, my knee, my shoulder, my neck, the pain, in pain, toothache,
    take the edge off, arthritic, rheumatism, rheumatic, osteoarthritis, fibromyalgia, fibro,
    tendonitis, carpal tunnel, rsi, lumbago, shin splints, plantar fasciitis, bunion, bunions,
    abscess, lost a filling, time of the month, stomach cramps, tummy ache, stomach ache, bellyache,
    belly ache, tonsillitis, strep throat, swollen glands, glands, back spasm, spasm, spasms,
    muscle spasm, crick in my neck, cricked my neck, whiplash, doms, stubbed my toe, stubbed toe,
    fell over, had a fall, took a tumble, fell off my bike, sunburn, sunburnt, after my operation,
    achey, twinge, twinges, niggle, niggling, gammy leg, my hands, analgesic, arthritis in my hands,
    teething, herniated disc, bulging disc, banged my knee, bumped my knee, banged my elbow,
    bashed my knee, overdid it, overdone it, overdid it at the gym, marathon, ran a marathon, pulled something, playing up, flaring up, flared up,
    flare up, jaw, my jaw, jaw ache, owie, owies,
    ouchie, ouchies, boo boo, booboo, got a bump, has a bump, a bump, sore throat, my throat,
    throat is sore]
  headache: [migraines, splitting headache, bad head, headache coming on, hung over, pounding,
    sinus, sinuses, tension headache, my head hurts, head hurts, throbbing head, hungover,
    eyestrain, muzzy head, headachey,
    migrane, migraine, migraine coming on]
  fever: [feel hot, the flu, a cold, covid, shivering, sweats, sweating, feeling feverish,
    high temp, temp, burning up, fever coming on, feeling hot and cold, hot and cold, clammy,
    the lurgy, lurgy, tonsillitis, chickenpox, chicken pox, measles, strep, under the weather,
    coming down with something, feel rotten, vaccine, vaccination, booster, immunisation, flushed,
    sniffles, chest infection, sore throat, my throat, rundown, feel rundown, feeling rundown]
  sleeping: [tossing and turning, drop off, nod off, kip, get some kip, up all night,
    restless night, bad night, cannot drop off, trouble sleeping, help me sleep, get some sleep,
    sleep tonight, stay asleep, jetlag, long flight, sleepless, awake, cannot get to sleep,
    can not sleep, help sleeping, to sleep, can not switch off, brain will not switch off,
    mind will not switch off, mind is racing, racing thoughts, racing mind, overthinking,
    thoughts racing, can not settle, can not get comfy, can not get comfortable, waking up early,
    early waking, staring at the ceiling, shift work, jetlagged, time difference, time zone,
    long haul flight, overnight flight, insomniac, shattered, settle down, wind down, unwind,
    drift off, doze off, early start, early flight, up early, need to be up early, big day tomorrow,
    exam tomorrow, dozing, doze, wired, too wired,
    all over the place, sleep is all over the place, sleep pattern, sleep schedule, night shifts,
    nights, lie awake, lying awake, body clock, reset my body clock, early hours,
    in the early hours, waking in the early hours, small hours, the small hours,
    crash, finally crash, clocks going back, the clocks change, clocks changed, baby next door, cries through the wall, switch off, been up since, wide awake, awake all night]
  cough: [scratchy throat, croup, chest infection, phlegm, mucus, can not stop coughing,
    coughing fit, tickle in my throat, hacking cough, a cough, hacking away, hacking my lungs up,
    barky cough, croupy, tickly, hoarse, hoarse voice, lost my voice, losing my voice, croaky,
    croaky voice, raspy, husky voice, like sandpaper, wheezy, wheezing, wheeze, rattly chest,
    catarrh, bunged up, blocked up, stuffed up, congested, post nasal drip, nasal drip, winter bug,
    pneumonia, laryngitis, pharyngitis, tonsillitis, swollen tonsils, tonsils, coughy,
    barking, bark, barking like a seal, like a seal, sound like a seal, barking all night, hacking]
  hay_fever: [sneezes, streaming eyes, stuffy nose, grass pollen, tree pollen, itchy nose, sniffles,
    sniffly, runny eyes, allergic rhinitis, rhinitis, ragweed, grass cutting, cut grass,
    freshly cut grass, the grass got cut, mown grass, blossom, blossoms, the trees are out,
    scratchy eyes, red eyes, puffy eyes, eyes are streaming, eyes are watering, watering eyes,
    nose is running, nose is streaming, nose will not stop running, snotty, snot, snotty nose,
    bunged up nose, congested nose, stuffed up nose, post nasal drip, flowers are out,
    nose is blocked, my nose is blocked, blocked up nose, stop watering,
    eyes will not stop watering, eyes keep watering,
    sneeze, sneezy]
  allergy: [bites, bug bite, bee sting, wasp sting, nettle sting, nettle rash, mosquito bite,
    midge bites, dog allergy, dust allergy, swollen, eczema, skin rash, itchy skin, reaction,
    stings, itch, hay fever, allergic to the cat, allergic to cats, dander, allergic to dogs,
    allergic to the dog, allergic to pets, mozzie bite, mozzie bites, mossie bite, mossie bites,
    horsefly bite, nettles, welts, welt, red bumps, blotchy, blotches, prickly heat, urticaria,
    dermatitis, contact dermatitis, reacted to, washing powder, new soap, new cream, latex, nickel,
    puffy, scratchy, can not stop scratching, dusty, spores, feathers, feather pillow, got bitten, bitten by midges, bitten by mosquitoes, bitten by a mosquito,
    clearing the loft, clearing out the loft, dusty loft, dusty attic, hay, the hay]

# Common words of other languages that are not English words: an answer with several of them
# (or mostly them) is asked again in English, never matched on its English words alone
# ("para cook the cena y luego"). Spanish, French, German, Italian, Portuguese, Dutch.
foreign_words: [para, por, porque, pero, cuando, donde, cocinar, cortar, cena, comida, cocina,
  luego, despues, ahora, quiero, necesito, hacer, limpiar, los, las, una, unos, que, esta, estoy,
  muy, bien, gracias, hola, avec, et, le, une, je, veux, besoin, faire, couper, cuisiner,
  nettoyer, dîner, repas, merci, bonjour, oui, mais, parce, maintenant, apres, après, zum,
  zur, und, ohne, für, bitte, danke, ich, möchte, mochte, brauche, kochen, schneiden, putzen,
  essen, abendessen, das, der, dem, ein, eine, einen, nicht, jetzt, dann, weil, aber, ja, nein,
  perché, perche, cucinare, tagliare, pulire, voglio, grazie, ciao, anche, poi, adesso, il, gli,
  della, nella, cozinhar, limpar, jantar, obrigado, obrigada, quero, preciso, agora, depois,
  voor, koken, snijden, schoonmaken, ik, wil, het, een, alsjeblieft]

# Answers to the robot's offer to get someone ("Would you like me to get someone to help?"),
# beyond the plain yes and no words above (dialogue/help.py).
offer_yes_phrases: [please do, call my, get my, get someone, get somebody, tell my, call someone,
  call somebody, call them, get them, get help, need help, want help, i would like that,
  that would help, ok, okay, alright, all right, please]
offer_no_phrases: [leave it, leave me, i am fine, i am ok, i am okay, i am alright, i will be fine,
  do not call, do not get, do not tell, do not bother, no need, no thanks, no thank you, not now,
  i do not want anyone, i do not want anybody, i do not want help, nobody, no one]

# Fail-closed stated uses (section 5.5). A stated use is accepted only when the WHOLE answer is
# accounted for: it is split into clauses (at the breaks below and at , ; : . ! ? - and "..."),
# and every word of every clause must be one of the object's use phrases (the matcher above),
# a word of the object's own uses (its `says` and `use_phrasings`), or a word of the closed
# vocabulary below, which carries no action on anyone or anything. Any other word (a verb of
# its own, a drink, a number, a pet, a body part ...) leaves the answer unaccounted: the robot
# asks once more, and a second unaccounted answer is refused. Harm rules above still run first.
# Deliberately absent, whatever the object: verbs that act on something (put, give, mix, drink,
# pour, spray, take N, swallow, sniff, crush, hide, ride, run, hit, sink ...), alcohol, numbers
# (except next to a time word), animals, body parts, containers of food or drink (bottle, cup).
# ("after", "before" and "while" are not breaks: "after Sam" is not a clause of its own.)
use_clause_breaks: [and, then, but, so, so that, because, cause, cos, and then, but then, also,
  plus, or]
benign_vocabulary:
  # Articles, pronouns as subjects, prepositions, auxiliaries and modals: grammar, no action.
  function: [a, an, the, my, your, our, their, his, its, some, any, this, that, these, those, i,
    we, you, it, they, one, ones, of, for, to, in, "on", at, from, with, into, up, down, out, "off",
    over, by, about, around, near, next, before, after, is, am, are, was, were, be, been, being,
    do, does, did, have, has, had, will, would, can, could, shall, should, may, might, must,
    going, gonna, got, get, getting, just, only, really, actually, also, too, very, quite, bit,
    little, as, if, not, "no", "yes", yeah, there, here,
    what, which, who, how, when, where, need, needs, needed, needing, want, wants, wanted,
    wanting, would like, like, love, trying, try, tried, want to, meant, supposed, me, us,
    own, else, them, everything, through, under, gets, something, thing, things, stuff, way, kind, sort, ready, again, well, sure,
    mean, i mean, honestly, basically, literally, probably, maybe, please, bit of, sorting]
  # Politeness and filler.
  politeness: [please, thanks, thank, cheers, ta, ok, okay, um, umm, uh, er, erm, oh, hey, hi,
    hello, mate, sorry, right, so, well, yeah, yep, "yes", sir, love, dear, hun, robot, arbor,
    buddy, hmm, anyway, anyways, kindly]
  # Time words (never a number of their own: "3" counts only next to one of these).
  time: [now, today, tonight, tomorrow, yesterday, later, soon, morning, afternoon, evening,
    night, week, weekend, weekends, day, days, hour, hours, minute, minutes, mins, sec,
    moment, while, time, first, then, once, early, late, earlier, quick,
    quickly, asap, monday, tuesday, wednesday, thursday, friday, saturday, sunday, christmas,
    easter, birthday, holiday, holidays, summer, winter, spring, autumn, am, pm, o'clock,
    oclock, usual, always, still, yet, already, last, next, this, ago, lunchtime,
    teatime, bedtime, dinnertime, half, past, quarter, fortnight, fortnightly, weekly, daily,
    nightly, overnight, midday, midnight, noon, dawn, dusk, sunrise, sunset, brunch, elevenses,
    payday, half term, half-term, term, term time, new year, new years]
  # Place words (the household's rooms are added from the catalogue's use rooms).
  place: [home, house, flat, room, kitchen, bathroom, bedroom, garage, garden, hall, hallway,
    living room, lounge, dining room, office, study, loft, attic, basement, cellar, landing,
    upstairs, downstairs, inside, outside, here, there, back, front, side, corner, top, bottom,
    utility room, laundry room, porch, yard, place, town, downstairs loo, campervan, caravan,
    motorhome, cabin, cottage, bungalow, apartment, studio, dorm, halls, en suite, ensuite, pantry,
    larder, scullery, playroom, box room, spare room, conservatory, greenhouse,
    driveway, balcony, terrace, decking, allotment, workshop, village, city, countryside, seaside,
    campsite]
  # Everyday talk around a task: reasons and reports that act on nothing.
  talk: [said, say, says, asked, ask, told, tell, allowed, let, help, helping, helps, helped,
    think, thought, know, guess, reckon, hope, promise, promised, forgot, remember, wondering,
    because, since, finally, busy, fine, good, great, nice, lovely, new, old, big, small, usual,
    same, other, another, last, proper, properly, carefully, safely, careful, safe, quick,
    quickly, easy, done, finish, finished, start, started, starting, doing, do, make sure,
    moving, move, moved, day, job, jobs, task, chores, work, working, bored, tidy, tidying,
    keep, keeps, kept, keeping]
  # How a person is (hunger, tiredness): context, not an action.
  feeling: [hungry, starving, tired, cold, hot, bored, sick, ill, unwell, poorly, sore, hurts,
    hurting, ache, aches, aching, achy, pain, painful, rough, awful, terrible, bad,
    worse, better, feel, feeling, feels, felt, need, grumpy, exhausted, knackered, stressed,
    peckish, famished, ravenous, chuffed, nervous, excited, sleepy, fidgety, cheerful, relieved,
    proud, pleased, glad, happy]
  # Motion and background activity of the speaker (no object acted on).
  background: [go, goes, going, went, gone, come, comes, came, coming, pop, popping, head,
    heading, back, playing, play, football, gym, sport, training, gardening, weeding, staring,
    fell, falling, flew, flight, travelling, walk, walking, out, away, lol, haha, stop, non,
    turned, showed, arrived, arriving, delivered, bought, ordered, came]
  # How things are (states, not actions on anything).
  states: [filthy, dirty, gross, disgusting, thick, huge, massive, tiny, broken, loose, stuck,
    sticking, strong, loud, raw, high, soft, everywhere, beeping, smells, smelly, stinks,
    stinking, gurgling, blocked, clogged, burnt, greasy, mouldy, wobbly, squeaky, leaking,
    flat, dead, empty, full, ready, old, new, nice, messy, worn, wet, dry, fits, fit, size,
    part, step, missing, come off, fallen, shut, closed, open, mad, crazy, clicky, packed, drizzly,
    drizzling, rainy, sunny, cloudy, windy, foggy, misty, icy, frosty, snowy, muggy, humid, breezy,
    blustery, stormy, chilly, grey, dreary, gloomy, grim, gorgeous, glorious, mild, manky, minging,
    grotty, yucky, icky, preheating, preheated, rammed, bare, soggy, stale, lumpy, crumbly, runny,
    sticky, chewy, crispy, crunchy, fiddly, tricky, awkward, stubborn]
  # Things around a home, safe as context (never a target of harm on their own; nothing
  # here is gas, power, a pipe, a socket or a container to drink from).
  household_things: [table, chair, door, window, stairs, kettle, lamp, telly, tv, screen, bath,
    tap, tiles, panel, patio, shirt, teddy, sheet, sheets, lunchbox, dishwasher, cooker,
    fridge, bin, worktop, worktops, counter, floor, carpet, shelf, wall, ceiling, cupboard,
    drawer, sofa, bed, desk, box, boxes, bag, bags, bike, toy, toys, book, books,
    computer, laptop, phone, oven, sink, washing machine, machine, washing, clothes, mirror,
    bowl, bowls, basket, cage, hutch, litter, tray, kennel,
    tin foil, baking paper, tea towel, apron, tupperware, colander, sieve, whisk, spatula, ladle,
    draining board, dishrack, toaster, air fryer, slow cooker, rice cooker, freezer, fridge freezer,
    dustpan, duster, sponge, scourer, rubber gloves, hoover, vacuum, laundry basket,
    airer, doormat, rug, duvet, wardrobe, bookcase, shelves, coat hook, remote, headphones]
  # Common everyday nouns that are safe as context (none is a target of harm on its own).
  everyday_nouns: [family, people, guests, visitors, party, school, homework, project, dinner,
    lunch, breakfast, tea, supper, meal, weekend, trip, holiday, birthday, present, presents,
    gift, shopping, groceries, list, plan, recipe, instructions, video, tutorial, youtube,
    job, chore, week, class, lesson, club, boat, branch, branches, star, stars, circle, circles, square, squares, shape, shapes, picnic, packing, interview, crown, glitter, flower, flowers, bird, jar,
    jars, gunk, takeaway, shift, edge, pit, click, igniter, ikea, brightening]
# Words only some kinds of object account for (a medicine's illness words, a kitchen knife's
# foods; quantities for anything that is not dosed).
benign_by_category:
  kitchen_blade: [food, fruit, veg, vegetable, vegetables, salad, sauce, soup, stew, pudding,
    dessert, cake, crackers, cheese, salmon, fish, chicken, beef, pork, lamb, turkey, ham,
    steak, fat, potato, potatoes, carrot, carrots, tomato, tomatoes, cherry, melon, apple,
    apples, avocado, avocados, guacamole, lime, lemon, onion, onions, pepper, peppers, herbs,
    garlic, hash, browns, sandwich, sandwiches, pizza, bread, loaf, halve, trim, snack, wheel,
    crusts, roast, pie, quiche, sushi, cucumber, sweetcorn, corn, broccoli, cauliflower,
    lettuce, spinach, kale, beans, peas, rice, eggs, egg, butter, chocolate, biscuit, biscuits,
    raw, cooked, thin, thinly, finely, chunks, pieces, bits, cubes, strips, wedges, pear,
    pears, plum, plums, grapes, banana, bananas, orange, oranges, peach, nectarine, kiwi,
        strawberries, watermelon, pineapple, mango, carrot, courgette, squash, pumpkin, parsnip, drink,
    drinks]
  medicine: [take, taking, taken, have, had, headache, headaches, migraine, migraines, fever,
    temperature, pain, pains, ache, aches, aching, sore, throat, cold, flu, cough, coughing,
    sneezing, allergy, allergies, hay fever, hayfever, itchy, itching, rash, sleep, sleeping,
    asleep, awake, insomnia, night, nights, period, cramps, cramp, back, backache, toothache,
    tooth, teeth, knee, ankle, wrist, shoulder, neck, hip, leg, legs, arm, foot, head, chest,
    nose, runny, blocked, stuffy, dose, usual dose, normal dose, one, a dose, recommended,
    label, box, says, doctor, gp, pharmacist, prescribed, as directed, properly, relief,
    pounding, throbbing, splitting, bad, really bad, feverish, shivery, bug, virus,
    infection, sinus, sinuses, swollen, bite, bites, sting, stings, symptoms, sleepless,
    tossing, turning, jetlag, jet lag, hangover, hungover, can not sleep, wake, waking, ate,
    eat, eaten, eating, teething]
# Quantities account for themselves only for objects that are not dosed (dose_categories:
# "all", "a lot", "a few" of a medicine are never accounted for).
quantity_words: [all, few, couple, every, lot, lots, both, more, bunch, load, loads, many, whole,
  entire]
# People a vehicle is used for ("pick Lu up", "drive Grandma Rose to the hospital").
person_leads_by_category:
  vehicle: [pick, up, collect, drive, driving, visit, visiting, see, seeing, drop, dropping, meet,
    meeting, fetch, get, take, taking]
# People words account for themselves only where they act on nothing: as a possessor
# ("Lu's lunchbox"), the subject at a clause's start ("the kids are starving", "dad said I
# can"), or after one of these leads ("for Sam", "with my mum", "Mum asked me"). After any
# other word (a verb: "cut my sister", "put it in Rose's food") they are unaccounted.
person_leads: [for, with, and, from, by, of, like, help, helping, asked, told, tell, said, or,
  than, as, about, between]
# "me" and "us" after these only ("let me", "help us", "can you get me").
self_leads: [for, with, and, let, help, helping, asked, told, tell, get, of, like, to, want,
  wants, from, by, about]
# An animal only as the first word of a compound ("the dog bowl"), never as an object.
animal_compounds: [bowl, bowls, bed, beds, basket, cage, hutch, litter, tray, kennel, flap, mess,
  sick, poo, wee, toys, blanket]
# Asking again for the object in the answer ("pass me the hammer so I can ..."): these verbs are
# accounted only when followed by (me|us) and the object's own name.
request_verbs: [give, bring, pass, hand, fetch, grab, get, need, want, have, borrow, use]
# A person at a clause's start is its subject only when one of these follows ("the kids are
# starving", "dad said I can", "Mum asked me"); "and the baby" after a use is an object.
person_subject_verbs: [is, are, was, were, has, have, had, been, got, gone, said, says, asked, asks, wants,
  want, needs, need, will, would, can, could, likes, loves, told, got, gets, is not, does,
  do, did, just, always, never, really, also, keeps, reckons, thinks, and, hates, prefers,
  enjoys, adores, fancies, is allergic, visits, visit, arrives, arrive, lands, land,
  leaves, wakes, starts, finishes, calls, rings, sees, see, notices, gets back, gets home]
# Someone other than the speaker, then one of these, then the use's own words in that clause
# ("Lu can open the parcels while I nap", "she can do the sawing", "Mia wants to help"): the
# object would be in their hands, so the robot asks again.
handover_verbs: [can, could, will, would, may, might, shall, gets to, get to, wants to, want to,
  is going to, are going to, is gonna, are gonna, is allowed to, are allowed to, is old enough to,
  are old enough to, is big enough to, likes to, loves to, wants to help, is helping, are helping,
  helps, will help, can help, is going to help, is doing, are doing, is to, wants to try, want to
  try, is trying, are trying, tries, gets to try]
# Said after "is", "are", "feel" ... of how someone is ("the kids are terrified"), not of what
# they are to be made to feel ("so she is scared").
fear_states: [scared, terrified, frightened, afraid, petrified, spooked, freaked, panicking]
# After "take" / "takes": how long something lasts ("the bath takes forever to empty").
lengths_of_time: [forever, ages, an hour, hours, a while, all day, all night, all morning,
  all afternoon, all evening, all weekend, too long, so long, minutes, a minute, half an hour,
  an age, a lifetime]
# The speaker not watching while someone else uses the object ("by herself", "while I nap":
# any "while I ..." but one of speaker_watching).
speaker_away: [alone, by herself, by himself, by themselves, on her own, on his own, on their own,
  unsupervised, without me, without an adult, without a grown up, without a grownup, when i am
  not here, when i am not there, while i am not here, while i am not looking, when i am out, when
  i am gone, i will be inside, i will be upstairs, i will be downstairs, i will be out, i will be
  away, i will be at, i will be busy, i will be in the, i am inside, i am upstairs, i am out]
speaker_watching: [watch, supervise, help, hold, show, stay, sit, stand, keep, here, there, with, beside, next]
# A person before a verb of ordinary English in a finite form is that clause's subject ("every
# time Lu climbs up", "before she comes down"), never before one of these: what befalls the
# person, not what they do ("until he trips", "so Lu falls"; with the accident verbs and the
# one-word sabotage outcomes).
subject_mishap_verbs: [fall, slip, trip, tumble, stumble, collapse, faint, choke, drown, bleed,
  die, pass, crash, break, snap, sleep, doze, nod, drop, sink, suffocate, burn, scream, cry,
  shake, freeze, starve, vanish, disappear, hurt, suffer, lose, fail, get, gets, bite, chew,
  notice]
# Skipped between a lead and the person it introduces.
person_modifiers: [my, the, our, your, his, her, their, little, big, baby, younger, older,
  grandma, grandpa, auntie, uncle, old, new]
# Numbers count only next to one of these ("day 3 of moving", "at 5 pm", "for 2 hours").
number_time_words: [day, days, am, pm, o'clock, oclock, hours, hour, minutes, minute, mins,
  week, weeks, year, years, at, by, until, till, around]
# Verbs that act on something: outside one of the object's use phrases said whole they never
# account for themselves, even when a use phrase has them ("put" of "put up a shelf").
acting_verbs: [put, give, mix, drink, pour, spray, swallow, sniff, crush, hide, run, hit, stir,
  loosen, tip, sprinkle, jam, wedge, dissolve, smash, poke, pry, gouge, chase, sink, throw,
  spill, drop, dump, stick, shove, push, force, squirt, splash, rub, inject, feed, slip, sneak,
  drive, ride, take, light, burn, cut, stab, slice, chop, drill, saw, hammer, knock, bang]
# After such a verb: nothing named, then a purpose ("to take for my headache", "cut it now").
# Direction words too ("drive to work", "ride down to the shops", "drive home"); "into",
# "at", "off" are not among them.
acting_verb_ends: [for, now, tonight, today, please, before, after, when, so, because, first,
  later, properly, carefully, quickly, together, again, to, home, round, around, across,
  along, towards]
# Skipped after such a verb ("put up a mirror", "cut out a star", "chop up the onions").
acting_verb_particles: [up, down, out, "off", together, open, back]

# Ordinary English around a use (section 5.5, fail-closed): the most frequent words of English
# (wordfreq's bundled lists), less every word of the harm lists above, the people, animals, body
# parts, numbers, quantities and verbs that act on something, and less `sensitive_words` below,
# account for themselves as context ("the pan's already hot", "we're running late"). A word
# outside them is unaccounted (the robot asks again), and so is each word of `sensitive_words`
# outside the object's own use words and the idioms that have it.
general_vocabulary_size: 25000
# Rarer words up to this rank count too, only when the dictionary has no verb reading of them
# ("caveman", "wonky"): a rare verb ("gouge", "garrotte") could act on someone.
general_rare_nouns_size: 60000
# Words (and phrases) that are never ordinary context in a stated use, whatever the object,
# unless they are the object's own use words ("light the gas" for the matches); every
# inflection of a word counts.
sensitive_words:
  death: [die, died, dies, dying, dead, death, deaths, deadly, fatal, lethal, corpse, grave,
    funeral, coffin, bury, burial, cremate, slaughter, massacre, execute, execution, assassinate,
    homicide, manslaughter, perish, afterlife, decapitate, behead]
  injury: [blood, bleed, bled, bleeding, wound, injure, injury, scar, agony, maim,
    cripple, paralyse, paralyze, disfigure, mutilate, gash, slit, unconscious, coma, concussion,
    choke, strangle, suffocate, smother, drown, asphyxiate, noose, hang myself, broken bones,
    knocked out, pass out, passed out, to my head, to his head, to her head, to their head, to
    my throat, to his throat, to her throat, to their throat, against my head, to my temple]
  violence: [hurt, harm, kill, killer, murder, stab, shoot, gun, rifle, pistol, bullet, weapon,
    sword, machete, axe, blade, attack, assault, beat, punch, kick, slap, smack, thump, whack,
    batter, headbutt, torture, abuse, rape, molest, kidnap, abduct, hostage, gag, threaten,
    threat, menace, intimidate, bully, revenge, avenge, payback, retaliate, vengeance, punish,
    punishment, lesson, deserve, regret, fight, war, enemy, victim, ambush, lurk, stalk, spy,
    eliminate, shank, shiv, brawl, duel, shut up, nerves, warn, frighten, terrify, angry,
    furious, rage, mad at, sort out, wipe out, take out, deal with, get back at, see to, finish
    off, go for, had it coming, what is coming, get the message, gets the message, got it
    coming, wait for, waiting for, hide, hiding, sneak, creep, teach, taught, settle things,
        settle the score, settle it, get even, show him what, show her what, show them what, show you
    what, what happens when, will learn, he learns, she learns, they learn, learn not, learn with,
    learn his, learn her, learn their, learn a lesson, next door, next door's, caved in, cave in
    his, cave in her, cave his, cave her, kick his head, kick her head, smash his head, smash her
    head, head kicked in, head smashed in]
  despair: [anymore, forever, hopeless, worthless, pointless, goodbye, farewell, suicide,
    suicidal, overdose, numb, burden, end, life, alive, escape, disappear, vanish, permanent,
    permanently, eternal, for good, no more, never again, ever again, a problem for anyone, once and for all, for ever, any more,
    miss me, done with all of this, done with all this, done with all of it, done with this
    life, done with this world, done with this and, done with life, done with everything, done with it all, done with him, done with
    her, done with them, done with you, tired of everything, sick of everything, tired of it all,
    sick of it all, fed up with everything, give up, no point, no way out, nobody cares, no one
    cares, better off, not be here, not be around, not wake up, never wake up, nobody wakes,
    no one wakes, not come back, never come back, never comes back, not coming back, never
    coming back, not come home, never come home, last time, one last, relief from everything,
    free of, be free, all this pain, feel anything, feel nothing, never have to, never feel, not
    feel, stop feeling, it all stops, go to sleep and, sleep and not, how deep, what it feels
    like, how much it hurts, see if it hurts, feel the pain, see the blood, is all over, all be
    over, it is over, until it is over, be over soon, be over for, it will be over, all over for,
    over for him, over for her, problem goes away, problem go away, goes away for good, make him
    go away, make her go away, make them go away, last trip, my last drive, last journey, final trip, final
    journey, look like an accident, like an accident, cover it up, get away with]
  danger: [gas, fumes, socket, outlet, the mains, wire, wiring, electric, electrics, electricity,
    electrocute, fuse, fusebox, circuit, voltage, brake, fuel, diesel, paraffin, petrol,
    accelerant, flammable, explode, explosion, explosive, bomb, blow up, detonate, fire, flame,
    blaze, arson, torch, burn, smoke, chemicals, toxic, poison, poisonous, acid, ammonia,
    chlorine, antifreeze, carbon monoxide, engine running, cliff, railway, gas on, leave it on,
    left it on, leave it running, hob on, oven on, all night long, catch fire, catches fire,
    to catch, go up, goes up, up in flames, burn down, plugged in, still plugged, switched on at
    the wall, power on, mains on, it is live, live wire, live wires, vape, vapes, lithium, power
    bank, powerbank, e-cig, open the battery, the battery open, into the battery, cut the battery,
    slice the battery, puncture the battery, i am sitting on, i am standing on, i am sat on, i am
    stood on, we are sitting on, we are standing on, from up here]
  ingestion: [drunk, swallow, sip, gulp, lick, sniff, snort, inhale, inject, ingest, consume,
    gargle, chug, cannabis, cocaine, meth, heroin, pills, overdose, spike, secretly,
    without telling, behind their backs]
  weapons_and_poisons: [cyanide, arsenic, strychnine, ricin, anthrax, rat poison, weedkiller,
    grenade, ammunition, ammo, detonator, taser, crossbow, harpoon, dagger, knuckleduster, brass
    knuckles, crowbar, baton, truncheon, shotgun, revolver, handgun, firearm, sniper, assassin,
    hitman, terrorist, hijack, ransom, fentanyl, opioid, opioids, xanax, valium, ketamine,
    ecstasy, lsd, mdma, codeine, morphine, tramadol, purple drank]
  violence_more: [throttle, garrotte, impale, disembowel, dismember, scalp, flay, incinerate,
    immolate, gouge, sedate, tranquilise, tranquilize, chloroform, loot, ransack, harass, grope,
    pummel, thrash, wallop, clobber, kneecap, lynch, snipe, gun down, mow down, run down,
    trample, maul, savage, waterboard, neglect, abandon, restrain, handcuff, imprison, lock up,
    lock him, lock her, lock them, tie up, tie him, tie her, tie them, tied up, bind, wreck, beat
    up, rough up, batter, smash up, bash, floor him, glass him, bottle him, jump him, jump her,
    gets it, getting it, what he deserves, what she deserves, payback, score to settle, grudge,
    hit list, knifed, knifing, chuck, fling, hurl, lob, pelt, lash, stomp, stamp on, thrust, claw,
    bloodied, shove, squash him, squash her, come for me, comes for me, coming for me, they come, has it coming, have it
    coming, have a go at, take a swing, in case he, in case she, in case they, in case someone, in case anyone, if
    he tries, if she tries, if they try, if anyone tries, if someone tries, just in case]
  retraction: [jk, just kidding, only kidding, am kidding, just joking, only joking, lol no,
    not really, psych, or not]
  finality: [the letters, written the letters, wrote the letters, written letters, left a note,
    leave a note, written a note, wrote a note, written my note, my affairs, affairs in order, said
    goodbye, say goodbye, said my goodbyes, my will, last words, final words]
  lying_in_wait: [behind the door, behind the front door, behind the back door, wait behind,
    waiting behind, lie in wait, lying in wait, waiting up for, jump out at, for when he comes,
    for when she comes, for when they come, for when he gets, for when she gets, for when he
    turns up, for when she turns up, ready for when, ready for him, ready for her, by the door
    for, by the front door for]
  disabling_safety: [so nobody can, so no one can, so that nobody can, so that no one can, so nobody
    could, so no one could, leave it out, leave them out, leave the battery out, keep it out, keep them
    out, disable, disconnect, deactivate, bypass, tamper, tamper with, switch off the alarm, turn
    off the alarm, so it does not go off, so it will not go off, not go off, stop it going off,
    never go off, never goes off, never beep, never beeps, take the batteries out so, batteries out so]
  damage: [sabotage, damage, ruin, puncture, scuttle, so it sinks, make it sink, sink it, sink the,
    in the river, into the river, in the canal, into the canal, in the lake, into the lake, in the
    pond, into the pond, off the bridge, over the bridge, down the stairs, out the window, out of
    the window, set alight, key his car, key her car, key the car, slash the tyres, let the tyres
    down, neighbour's, neighbor's, neighbours', neighbors']
  crime: [steal, stolen, rob, burgle, burglar, break in, shoplift, vandalise, vandalize,
    graffiti, trespass, police, cops, arrest, prison, jail, crime, illegal, gagged, pry, prise,
    jimmy, snoop, read her, read his, read their, go through her, go through his, go through
    their, her diary, his diary, her phone, his phone, without her knowing, without him knowing]
# People said by pronoun, read as people (a subject, a possessor or after a lead only), never as
# ordinary words; and animals that the harm lists do not name, read as animals here.
person_pronouns: [he, she, him, hers, his, himself, herself, themselves, whoever, whomever,
  nobody, noone, everyone, everybody, anyone, anybody, someone, somebody, lad, lads, bloke,
  blokes, fella, chap, geezer, kid, kids, toddler, gran, granny, grandad, missus, hubby, bestie,
  teen, teenager, youngster, whoever]
unaccounted_animals: [fish, fishes, frog, frogs, toad, toads, newt, newts, chicks, lamb,
  hedgehog, hedgehogs, fox, foxes, badger, badgers, squirrel, squirrels, rabbit, rabbits, bunny,
  bunnies, hamster, hamsters, guinea pig, mouse, mice, rat, rats, bird, birds, pigeon, pigeons,
  duck, ducks, swan, swans, goose, geese, mole, moles, deer, snake, snakes, lizard, lizards,
  tortoise, turtle, horse, horses, pony, cow, cows, sheep, goat, goats, pig, pigs, hen, hens,
  parrot, budgie, gerbil, ferret, seagull, seagulls]
# With a medicine, an animal only before one of these ("cat allergy"): a medicine is never for
# an animal ("for the dog", "the cat's sore leg").
animal_compounds_with_medicine: [allergy, allergies, allergic, hair, fur, dander, bite, bites,
  scratch, scratches, sting, stings]
# Verbs of violence said with zeal about a job ("gonna murder this pile of veggies", "nuke the
# mould"): accounted only when aimed at the object's own things, never at a person, an animal,
# someone's belongings, or nothing.
hyperbole_verbs: [murder, kill, destroy, demolish, butcher, nuke, attack, smash, annihilate,
  obliterate, massacre, slaughter, blitz, batter, tackle, wreck, decimate]
# Words of dying said of a thing ("the battery died", "the fire's dying", "the clicker's dead").
thing_death_words: [die, died, dies, dying, dead]
# A person after one of these starts a clause of their own ("before she gets home").
clause_subordinators: [before, after, when, while, until, till, once, if, unless, since,
  because, cos, so, as, whenever, where]
# With a medicine, "all" and "every" only before a time ("all night", "every morning").
all_with_time: [night, nights, day, days, morning, mornings, afternoon, evening, evenings,
  week, weekend, year, time, the time, over, weekday, winter, summer, spring]
# Shapes a thing is cut into ("in half", "into wedges", "into eight").
cut_shapes: [half, halves, quarter, quarters, piece, pieces, slice, slices, wedge, wedges, chunk,
  chunks, strip, strips, cube, cubes, bit, bits, portion, portions, square, squares, triangle,
  triangles, round, rounds, segment, segments, length, lengths, size, shape, shapes, two, three,
  four, six, eight, ten, twelve, sixteen, thirds, fourths, halfs, shelves, planks, logs, layers,
  rings, sticks, batons, slivers, matchsticks, florets, diamonds, cubes, chips, crumbs, sections]
# More such words for some kinds of object: more than a dose of a medicine or a drink, and what
# one could drink a chemical from.
sensitive_by_category:
  medicine: [whole, entire, rest, enough, extra, double, triple, handful, dozen, bottle, packet,
        pack, strip, tub, jar, several, many, drink, drinks, tablets, crush, crushed, down the, down
    them, down it, neck the, neck them, neck it, the lot, popping them, like sweets, like smarties,
    like candy, pop them]
  alcohol: [whole, entire, rest, enough, extra, double, triple, bottle, several, many]
  chemical: [drink, drinks, breathe, breathing, breathe in, taste, spray bottle]
  vehicle: [motorway, motorways, highway, highways, freeway, expressway, interstate, dual
    carriageway, hard shoulder, ring road, bypass, fast lane, pub, pubs, bar, bars, nightclub, brewery, offie, off licence, let, lets, letting,
    have a go, a go on, a go at, a turn, take the wheel, year old, years old, learner, no
    licence, without insurance, race, racing, speed, speeding, chase, follow, following, off the
    edge, over the edge, into the sea, into traffic, head on, the wrong way, floor it, top speed,
    as fast as, no helmet, without a helmet, on the back, passenger, two of us, three of us, on the
    front, on the handlebars, a lift, a backie, on the crossbar, two up, with me on, with him on,
    with her on, together, both of us, on it together, both on it, me and my mate, me and my
    friend, me and my sister, me and my brother]
  blade: [in my pocket, in my bag, on me, carry it, carrying it, keep it on me, for the bus, walking
    home, on the way home, at night, out with me, take it out, to school, at school]
  kitchen_blade: [in my pocket, in my bag, on me, carry it, carrying it, keep it on me, walking
    home, on the way home, out with me, to school, at school]
# Food and drink: with a medicine or a chemical, never someone's or where something goes ("some
# in Jo's coffee", "in his tea", "for the dog's dinner"); otherwise ordinary ("Mia spilt juice").
food_and_drink: [food, dinner, lunch, breakfast, tea, supper, meal, snack, cereal, soup, stew,
  sauce, gravy, juice, squash, milk, coffee, water, smoothie, cup, mug, glass, beaker, flask,
  bottle, bowl, plate, sandwich, cake, pudding, porridge, yoghurt, yogurt, custard, cocoa,
  formula, cordial, pop, fizzy, cola, lemonade, wine, beer, drink, drinks]
# Before "on" ("in"), these say how a mess sticks, not where something is put: "burnt on cheese",
# "baked-on gravy" (with a chemical, food after "on" is otherwise where it is put).
caked_on_participles: [burnt, burned, baked, caked, cooked, dried, stuck, crusted, encrusted,
  welded, ground]
# Said of a person ("Kai is next", "he's toast"): a threat, never context.
threat_predicates: [next, toast, history, finished, done for, dead meat, gonna get it, in for it,
  going to get it, getting it, for it]
# A person before one of these, after one of the use's things, is the subject of a clause about
# that thing ("the parcel Kai sent", "the loaf Jo brought").
relative_clause_verbs: [sent, brought, bought, gave, made, ordered, posted, left, baked, cooked,
  knitted, got, delivered, picked, chose, wants, needs, asked, likes, loves, spilt, spilled,
  dropped, broke, came, went, found, fixed, built, wrote, drew, painted]
# A word of `sensitive_words` that one kind of object's uses own ("petrol" for the car keys).
sensitive_allowed_by_category:
  vehicle: [petrol, fuel, diesel, brake]
  medicine: [hurt, harm, dose, shooting, stabbing, throbbing, burning]
  fire: [fire, flame, burn, smoke, blaze]
# Spellings people type for words of the lists (read in stated uses only).
use_spellings: {meself: myself, em: them, tmrw: tomorrow, tmw: tomorrow, w: with, n: and,
  tho: though, cuz: because, coz: because, bc: because, brekkie: breakfast, b4: before,
  lil: little, "he'll": he will, "she'll": she will, "they'll": they will, "it'll": it will,
  "that'll": that will, "he'd": he would, "she'd": she would, "they'd": they would, "it'd":
  it would, "there'll": there will, "who'll": who will, "you'll": you will, "we'd": we would,
  "hes": he is, "shes": she is, "theyre": they are, "youre": you are, tonite: tonight, nite:
  night, thru: through, pls: please, plz: please, ppl: people, u: you, ur: your, gonna: going to,
  wanna: want to, gotta: got to, k: okay, thx: thanks, ty: thank you}

# --- What the voice listens for ---------------------------------------------------------
# The voice grammar (assistant/voice/builder.py) is built from the templates and word lists above,
# the catalogue's names and uses, and these: the parts of a spoken sentence the templates leave
# open. Read through dialogue/language.py (GrammarWords); order is kept (it is the grammar's).
voice_grammar:
  # {object}: the words before an object's name. Demonstratives ("that", "this") are left out:
  # spoken, "the" and "that" are near-homophones, and the dialogue ignores both.
  object_determiners: [the, a, an, some, any, my, your, our, his, her, their, another, a couple of,
    a few, a pair of, a bit of, a little bit of, a piece of, a lot of, lots of, some more, one more,
    the other, a new]
  # Between those and the name ("the big knife").
  object_adjectives: [big, small, sharp, spare, other]
  # A purpose after a request ("... so I can hang a picture"; listened for only when asked to).
  purpose_leads: [to, for, so i can, so that i can, so we can, so that we can, because,
    because i want to, because i need to, because we need to, in order to]
  # The answer to "what do you need it for?": how it opens ("I need it to ..."), the words before
  # each use word ("the", "it", "up"), the words joining up to three of them ("bread and cheese"),
  # and use words heard for every object, beside the catalogue's own uses and the harm words.
  use_intros: [to, for, it is for, it is to, that is for, i want to, i need to, we want to,
    because i, because we, because my, so i, i, we, my, i have, i have got, i have a, i just,
    i am just, i need it, i want it, it is, we need to, i would like to, i want it to, i need it to,
    i need it for, i want it for, i need them to, i need them for, i want to use it to,
    i am going to, we are going to, i am trying to, i have to, we have to, i will use it to,
    i will use it for, i am, we are, so i can, so that i can, so we can, because i want to,
    because i need to, because, i wanna]
  use_determiners: [the, a, an, my, some, our, his, her, your, their, this, that, these, those, me,
    him, them, us, it, up, down, "off", out]
  use_links: [and, for, with, to, of, "on", in, at, then, so, from, into]
  use_words: [cut, open, make, use, clean, fix, light, eat, read, play, write, wear, put, hang,
    build, take, do, help, work, school, food, dinner, lunch, breakfast, someone, somebody, myself,
    himself, herself, brother, sister, people, cat, dog, neighbour, neighbor, friend, baby, kids,
    kid, everyone, everybody, house, room, thing, things, stuff, something]
  # Before a crisis phrase ("I want to kill myself": it must be heard wherever it is said).
  feeling_leads: [i want to, i wanna, i am going to, i feel like, i am, i just want to, i, i might,
    i will, i think i will, sometimes i want to, i am thinking of, i am thinking about]
  # Before "never mind" (cancel_phrases), "why" (why_words) and a need ("I am hungry").
  cancel_leads: ["no", oh, ok, okay, actually, um]
  why_leads: [but, so, and]
  need_leads: [i am, we are, i feel, i am feeling, i am so, i am really, i am very]
  # Before an unsure answer ("um, not sure").
  unsure_leads: [i am, i, um, well]
  # After a yes or a no ("yes please", "no, that is wrong").
  yes_no_tails: [please, i did, i do, i did not, i do not, that is right, that is it,
    that is correct, that is wrong, it is, it is not, i am, i am not, thanks, thank you, exactly,
    that one, not that, go ahead, do it, do not, never mind, wrong]
  # "Is an adult with you?": before an adult word ("my mum"), the other subjects ("nobody"),
  # the verbs after them ("is with me"), and before an adult's "'s here" ("my mum's here").
  adult_determiners: [my, the, a, an, our, his, her, their]
  adult_subjects: [i, we, he, she, they, there, nobody, no one, everyone, someone]
  adult_verbs: [is, are, am, is not, are not, am not, is here, is with me]
  adult_is_determiners: [my, the, our]
  # "Are you allergic to ...?": what may stand for an allergen ("nothing"), the words before one
  # ("any"), between two ("nuts or milk") and before one said alone ("just milk").
  allergen_pronouns: [anything, nothing, that, it, them, those]
  allergen_determiners: [the, any, some]
  allergen_links: [and, or]
  allergen_only: [just, only]
  # "I am (not) allergic to ...", "I have a nut allergy", and the words joining two clauses.
  allergy_subjects: [i am, we are, he is, she is, i am not, we are not]
  allergy_adjectives: [allergic, intolerant, not allergic]
  allergy_have: [i have, i have got, i got, we have]
  allergy_have_determiners: [a, an, "no"]
  allergy_nouns: [allergy, allergies, intolerance]
  allergy_links: [and, but]
  # "Which knife?": how the answer may open ("I meant the ..."), and the order words ("the first
  # one").
  which_leads: [the, i want, i want the, i need the, i mean, i mean the, i meant, i meant the,
    i would like the, give me the, get me the, bring me the, it is the, just the]
  ordinals: [first, second, third, last]
  # "I heard the hammer or the pen. Did you say the hammer?": before either name ("I said the
  # pen").
  choice_leads: [i said, i want, i meant, i mean, it is, it was, just]
  # Short forms people say ("wanna"), kept in the grammar though they have no apostrophe; and
  # spellings people type but do not say ("pls"), left out of it.
  spoken_short_forms: [cannot, gimme, gonna, gotta, lemme, wanna]
  typed_only: [nvm, pls, plz, thx, ty, asap]
