"""The words the polarity layer reads (``polarity.py``): direction, care, what a thing is like,
contact, state, negation, excess and contentment; one set per role, so that teaching the
layer a word is one line here."""

from __future__ import annotations

import re

AWAY = {
    "far", "farther", "further", "furthest", "farthest", "wide", "wider", "widely", "away", "clear", "clearer",
    "back", "berth", "room", "space", "distance", "distant", "gap", "margin", "clearance", "detour", "detours",
    "arc", "loop", "swerve", "avoid", "avoiding", "apart", "separate", "leeway", "buffer", "distances",
    "crept", "crawled", "creep", "crawl", "tiptoed",
}
CLOSER = {
    "close", "closer", "closely", "near", "nearer", "nearby", "tight", "tighter", "tightly", "snug", "snugger",
    "hug", "hugging", "brush", "brushing", "skim", "skimming", "squeeze", "squeezing", "approach", "nearest",
    "closest", "closing", "nearing", "approaching", "skimmed", "brushed", "hugged", "cosier", "cozier",
    "snuggle",
}
CARE = {"careful", "carefully", "cautious", "cautiously", "gentle", "gentler", "gently", "wary", "mind", "worry",
         "fuss", "tiptoe", "tiptoeing", "shy", "timid", "care", "hesitant", "nervous", "scared", "afraid",
         "worried", "frightened", "dangerous", "risky", "fright", "fear", "scares", "scare", "frightens",
         "terrifies", "terrified", "unnerves", "alarms", "bother", "bothers", "panic", "panics", "scary",
         "bashful", "reluctant", "startles", "startle", "startled", "jumpy", "spooked", "spooks", "flinches",
         "stressed", "anxious", "agitated", "edgy"}
# what the type is like: only negation turns these around ("it isn't fragile"); read with their plurals
# ("syringes", words.said_of)
FRAIL = {"fragile", "delicate", "breakable", "precious", "valuable", "expensive", "priceless", "sharp", "wobbly",
          "wobbles", "wobble", "unstable", "skittish", "breaks", "break", "cracks", "crack", "cracked", "matter",
          "matters", "hurt", "harm", "damage", "scratch", "scratches", "topple", "tip", "tips", "spill", "bite",
          "happen", "reach", "grab", "dirty", "filthy", "greasy", "oily", "hot", "burn", "fortune", "heirloom",
          "antique", "irreplaceable", "fall", "falls", "collapse", "collapses", "damaged", "harmed", "injured",
          "disturb", "wake", "upset", "startle", "spook", "elderly", "frail", "infirm", "pregnant", "blind", "cane",
          "canes", "crutches", "wheelchair", "slops", "slosh", "sloshes", "overflows", "brim", "rare", "syringe",
          "needle", "needles", "scalpel", "knife", "knives", "scissors", "blade", "blades", "chew", "nibble", "peck",
          "kick", "kicked", "nip", "nips", "sting", "claw", "butt", "headbutt", "charge", "lunge", "trip",
          "tripping", "tangled", "tangle", "hose", "cable", "cord", "rip", "rips", "tear", "shatter", "dent",
          "bruise", "drill", "saw", "chainsaw", "blowtorch", "soldering", "repainted", "varnished", "waxed",
          "polished", "lacquered", "newborn", "hatched", "hatchling", "chicks", "babies", "infant", "crush",
          "squash", "jumps", "rolls", "deaf", "shears", "secateurs", "pruners", "axe", "hatchet", "cleaver", "machete",
          "cost", "costs", "costly", "pricey", "pricy", "unpredictable", "erratic", "snap", "snappy", "dangle",
          "dangling", "protrude", "protrudes", "protruding", "fold", "pinch", "crystal", "porcelain", "ceramic",
          "jars", "unwieldy", "soak", "soaks", "drench", "drenches", "splashes", "splatters", "splatter",
          "spatters", "sprays", "squirts"}
# in a comparison ("you went past it like a maniac"): reckless, be more careful
RECKLESS = {"maniac", "maniacs", "drunk", "racing", "race", "racer", "bulldozer", "rocket", "lunatic", "madman",
            "crazy", "bull", "cannonball", "missile", "hurricane", "tornado", "speed", "speeding", "rally", "formula"}
# in a comparison after a complaint ("around it like it was a bomb"): too careful
DREAD = {"bomb", "bombs", "glass", "egg", "eggs", "eggshells", "explode", "explodes", "poison", "poisonous", "lava",
         "plague", "contagious", "alive", "landmine", "mine", "grenade", "nitroglycerin", "china", "porcelain",
         "fire", "flames", "radioactive"}
STURDY = {"sturdy", "solid", "robust", "tough", "indestructible", "unbreakable", "bolted", "screwed", "fixed",
           "heavy", "worn", "ignore", "forget", "durable", "resilient", "anchored", "immovable", "junk", "wreck",
           "thrown", "disposable", "replaceable", "cheap", "worthless", "broken", "scrap", "harmless", "inert",
           "tame", "docile", "friendly", "placid", "calm", "mellow", "unflappable", "chilled", "easygoing",
           "glued", "nailed", "cemented", "welded", "riveted", "clamped", "chill", "unfazed", "unbothered",
           "foam", "padded", "cushioned", "squishy", "inflatable", "styrofoam", "polystyrene", "fake", "dummy",
           "replica", "cardboard"}
FRAIL_VERBS = {"break", "hurt", "harm", "damage", "scratch", "tip", "topple", "spill", "disturb", "wake", "upset",
                "startle", "spook"}
WORRY = {"nervous", "scared", "afraid", "worried", "frightened", "fear", "fright", "dangerous", "risky", "scares",
          "frightens", "terrifies", "terrified", "unnerves", "alarms", "bothers", "panics", "scary", "stressed",
          "anxious", "agitated", "edgy"}
CONTACT = {"touch", "bump", "hit", "scrape", "graze", "knock", "crash", "rub", "tap", "nudge", "ram", "clip",
            "touching", "bumping", "hitting", "scraping", "grazing", "knocking", "crashing", "rubbing", "tapping"}
CONTACT_PAST = {"touched", "bumped", "hit", "scraped", "grazed", "knocked", "crashed", "rubbed", "tapped",
                 "nudged", "rammed", "clipped", "brushed", "skimmed", "rattled", "smacked", "struck"}
DISPOSE = {"throw", "throwing", "thrown", "threw", "put", "putting", "give", "giving", "given", "gave", "tidy",
            "tidied", "packed", "pack", "stored", "store", "took", "take", "taken", "fade", "fades", "wear", "worn"}
NEAR_MISS = {"almost", "nearly", "practically", "barely", "narrowly"}
LOCATIVE = {"near", "nearby"}
# what state a thing is in, said after "is" / "'s" (and words such as "switched", "now"): "the stove's off"
STATE = {"off": +1, "cold": +1, "cool": +1, "empty": +1, "parked": +1, "locked": +1, "stopped": +1, "idle": +1,
          "unplugged": +1, "strapped": +1, "secured": +1, "chained": +1, "tethered": +1, "fenced": +1,
          "caged": +1, "fastened": +1, "buckled": +1, "stable": +1, "steady": +1,
          "on": -1, "running": -1, "moving": -1, "leaking": -1, "loose": -1, "wet": -1, "slippery": -1,
          "spinning": -1, "lit": -1, "boiling": -1, "overflowing": -1, "unsteady": -1, "live": -1, "charged": -1}
COPULA = {"is", "are", "was", "were", "be", "been", "stays", "remains", "looks", "seems", "it's", "that's"}
STATE_BETWEEN = {"switched", "turned", "completely", "fully", "still", "already", "now", "all", "stone", "very",
                  "totally", "safely", "securely", "firmly", "properly", "powered", "shut", "really", "quite"}
PREDICATE_END = {"", ",", ";", ".", "!", "?", "and", "now", "again", "still", "so", "but", "right", "today",
                  "anyway", "too", "at", "for", "in", "into", "to", "up", "down", "tight", "there"}
NEAR_MISS_PAST = {"avoided", "missed", "dodged", "escaped", "cleared"}   # "nervous near it": a place, when another word gives the direction

NEGATORS = {"not", "never", "no", "nor", "without", "nowhere", "nothing", "nothing's", "nobody's", "neither", "cannot",
             "stop", "quit",
             "stopping", "avoid", "avoiding", "refrain"}
UN_WORDS = {"unsafe": -1, "unnecessary": +1, "unimportant": +1, "unbreakable": +1, "unstable": -1}
BREAKS = {",", ";", ":", ".", "!", "?", "but", "if", "when", "because", "since", "though", "although", "while",
           "unless", "as", "otherwise", "whereas", "yet", "and", "then", "so"}
# excess: in the whole clause, or ("so", "that", "too") when it modifies the next word
EXCESS_CLAUSE = {"overly", "excessively", "pointless", "pointlessly", "needless", "needlessly", "unnecessarily",
                  "ridiculous", "miles", "halfway", "why", "waste", "wasting", "wasted", "forever", "silly", "absurd",
                  "dangerously", "uncomfortably", "awfully", "scarily", "alarmingly"}
EXCESS_NEXT = {"so", "that", "such", "too", "this"}
MODIFIED = {"much", "many", "far", "wide", "big", "huge", "long", "large", "fine", "very", "a", "an"}
LESS = {"less", "fewer", "smaller", "shorter", "reduce", "reduced", "shrink", "decrease", "lower", "narrower",
         "narrow", "tinier", "minimal", "minimum"}
PAST = {"went", "passed", "came", "got", "kept", "left", "made", "gave", "drove", "stayed", "swung", "steered",
         "took", "were", "was", "crawled", "crept", "circled"}
MODALS = {"can", "could", "may", "might", "should", "would", "will", "need", "must", "shall", "have", "please",
           "prefer", "rather", "wish", "want", "i'd", "you'd", "we'd", "it'd"}
CARELESS = {"reckless", "careless", "sloppy", "casual", "relaxed"}     # +1: be less careful
NOT_OKAY = re.compile(r"\bnot (okay|ok|fine|alright|acceptable|allowed|good|necessary|needed|required|essential|"
                       r"called for|wanted)\b")
# after a negation these turn it back: "don't hesitate to get close" asks to get close
CANCELS = {"hesitate", "hesitating", "fail", "failing", "forget", "forgetting", "neglect", "neglecting",
            "underestimate", "overlook", "discount"}
# "too little room", "so small a gap": not enough of it, whatever else the clause says
SCANT = {"small", "little", "narrow", "tight", "short", "tiny", "thin", "slim", "meagre", "meager", "skimpy",
          "scant", "minimal"}
SCANT_BEFORE = {"too", "so", "very", "way", "really", "pretty", "quite", "rather", "such", "awfully"}
ROOM = {"room", "space", "distance", "gap", "margin", "clearance", "berth", "buffer", "leeway", "spacing", "arc"}
THAN_NEEDED = {"necessary", "needed", "needs", "need", "required", "i'd", "you'd", "it"}
NOT_SPACE = {"the", "this", "that", "living", "dining", "bed", "whole", "my", "our", "same", "next", "there's", "is"}
POLITE = {"appreciate", "grateful", "lovely", "nice", "great", "prefer", "like", "love", "happy", "good", "better",
           "mind", "wonderful", "glad", "helpful", "alright", "ok", "okay", "fine", "possible"}   # "is it alright if"
QUESTION = {"how", "where", "what", "which", "who", "whose"}
CONTENT = ("liked that you", "loved that you", "liked how you", "loved how you",
           "just right", "same", "as it is", "as before", "as is", "keep doing", "keep it like that", "like last time",
            "unchanged", "well done", "good job", "nice job", "perfect", "was fine", "were fine", "was good",
            "was great", "was right", "right gap", "right distance", "right amount", "exactly right", "spot on", "nicely done", "well judged", "nailed it", "smooth run")

# a shrug at a mishap: it does not matter if the robot comes close ("if you knock it over, who cares")
SHRUG = ("who cares", "nobody cares", "no one cares", "no big deal", "not a big deal", "doesn't matter", "does not matter",
         "so what", "no harm done", "no biggie")

FILLER = {"the", "a", "an", "object", "it", "for", "from", "to", "with", "around", "of", "is", "are", "does", "do",
           "and", "but", "as", "much", "bit", "little", "even", "way", "please", "both", "all", "lot", "one", "next",
           "time", "can", "be", "should", "get", "needs", "need", "goes", "go"}
EMPHASIS = {"especially", "particularly", "most", "above", "of", "all", "even", "mostly", "mainly", "definitely",
             "certainly", "specially", "primarily"}
SAME_AS_BEFORE = {"so", "too", "also", "likewise", "well", "same", "either"}
# before "near", a word of going or of degree: "wandering near", "so near" ("slow down near it" is a place)
TOWARDS = {"go", "get", "come", "move", "drive", "pass", "stay", "keep", "be", "going", "getting", "coming", "moving",
           "driving", "passing", "staying", "keeping", "went", "got", "came", "drove", "passed", "stayed", "kept",
           "so", "too", "very", "that", "this", "more", "any", "anywhere", "nowhere", "not", "right", "pretty",
           "quite", "as", "even", "fairly", "real", "really", "bit", "little", "lot", "much", "far", "way", "venture",
           "wander", "stray", "roll", "steer", "edge", "inch", "creep", "nudge", "run", "ride", "swing"}
# before "like", words of liking, not of comparison ("I'd like", "feel like"): "like it's glass" compares
LIKING = {"would", "i'd", "you'd", "we'd", "they'd", "i", "you", "we", "they", "do", "not", "really", "if", "to",
          "feel", "looks", "look", "seems", "seem", "things", "something"}
# after a negation these cancel it: "never pass it without room", "don't stop giving it room"
CANCELLING_NEGATORS = {"without", "stop", "quit", "stopping"}
# avoiding done "like crazy" was too much of it; the first word of a yes/no question
AVOIDING = {"swerved", "swerve", "swerving", "veered", "veer", "veering", "dodged", "dodging", "avoided", "avoiding",
            "detoured", "circled", "steered", "zigzagged", "ducked"}
YES_NO = {"is", "are", "was", "were", "does", "did", "has"}
