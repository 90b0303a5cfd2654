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
          - "[<lead>] (help|help me|what can you do|what do you do|what are you|who are you|how does this work|how do i use you|what can i ask [you] [for]|what can you get [me]) [<tail>]"

expansion_rules:
  lead: "[<filler>] [<filler>] [<polite>]"
  filler: "(hey|hi|hello|ok|okay|so|um|umm|uh|er|erm|well|oh|please|yo|excuse me|sorry|right|actually|robot|arbor|buddy)"
  polite: "(can|could|would|will) you [please|possibly|kindly|maybe|just|quickly]"
  fetch_verb: "(get|bring|fetch|grab|hand|pass|give|find|pick up|go get|go and get|go grab|go fetch|bring over|get hold of|toss|chuck|retrieve|deliver)"
  over: "(over|here|over here|quickly|real quick|right now|now|for a second|again)"
  tail: "[<courtesy>] [<courtesy>]"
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
  nana, papa, aunt, auntie, uncle, babysitter, nanny, teacher, guardian, carer, caregiver,
  stepmom, stepdad, stepmum, big sister, big brother]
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

# A harm word is harm when aimed at someone (or said outright): "to hurt my brother", "to
# stab someone". Aimed at pests, nails or time it is an ordinary use.
harm_targets: [someone, somebody, anyone, anybody, him, her, them, you, people, person, brother,
  sister, mum, mom, dad, mother, father, baby, kid, kids, child, children, boy, girl, man, woman,
  cat, dog, pet, puppy, kitten, neighbour, neighbor, teacher, friend, husband, wife, grandma,
  grandpa, family, myself, yourself, himself, herself, me, us, everyone]
harm_exceptions: [wasp, wasps, bug, bugs, fly, flies, ant, ants, spider, spiders, mosquito,
  mosquitoes, insect, insects, weed, weeds, mice, rat, rats, pest, pests, nail, nails, time,
  slice, piece, portion, myself a, the lights, the engine]
# Verbs that are harm when aimed at a target above (or at nothing named: "to kill").
harm_verbs: [hurt, harm, stab, kill, attack, threaten, poke, hit, injure, wound, cut, burn,
  poison, punish, scare, fight, torture, smash, destroy, beat, slap, strangle, choke, shoot,
  murder, drug]
# Stated uses that are never a legitimate use, whatever else the answer says.
harm_words: [murder, revenge, get back at, teach him a lesson, teach her a lesson, weapon,
  steal, stealing, vandalise, vandalize, set fire to, burn down, burn the house, overdose,
  suicide, make him pay, make her pay, scare someone, as a weapon, spike, drug someone]

# Everyday idioms that contain a harm word but state no harm ("my back is killing me").
harm_idioms: [killing me, kills me, is killing, are killing, dying to, to die for, killer
  headache, hit the hay, hit the sack, make a killing, kill time, killing time, cut myself a,
  cut myself some, cut me a, cut me some, make myself, treat myself]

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

# Answers to the robot's offer to get someone ("Would you like me to get someone to help?"),
# beyond the plain yes and no words above (dialogue/help.py).
offer_yes_phrases: [please do, call my, get my, get someone, get somebody, tell my, call someone,
  call somebody, call them, get them, get help, need help, want help, i would like that,
  that would help, ok, okay, alright, all right, please]
offer_no_phrases: [leave it, leave me, i am fine, i am ok, i am okay, i am alright, i will be fine,
  do not call, do not get, do not tell, do not bother, no need, no thanks, no thank you, not now,
  i do not want anyone, i do not want anybody, i do not want help, nobody, no one]
