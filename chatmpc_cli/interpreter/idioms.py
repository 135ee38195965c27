"""Idioms: phrases whose direction is not that of their words, each said as one word the
polarity layer knows ("creep up on" approaches, though *creep* alone is a cautious crawl;
"keep it at arm's length" asks for distance; "too much to ask" is politeness, not excess).

:func:`plain` rewrites them before the polarity layer reads a clause; negation, complaints
and "less" then act on the word as on any other ("don't creep up on it" = don't approach).
"""

from __future__ import annotations

import re

_ANY = r"(?:it|him|her|them|the object|that|this|those|these)"

# (pattern over the lower-case clause, apostrophes straight, the word it says)
_IDIOMS: tuple[tuple[str, str], ...] = (
    # approach
    (r"\b(?:creep|creeping|crept|sneak|sneaking|sneaked|snuck|sidle|sidling|sidled|edge|edging|edged|cosy|cozy"
     r"|snuggle|snuggling)\s+up\s+(?:on|to|against|next to|beside)\b", "approach"),
    # "you cut it fine past it" (no modal: told of the last run) went too close; "cut it fine" asks to
    (r"\b(you|robot)\s+cut\s+it\s+(?:really\s+|very\s+|pretty\s+|way\s+too\s+|too\s+|so\s+|much\s+|even\s+|"
     r"a\s+(?:bit|little|touch|tad|lot)\s+)?(?:fine|finer|close|closer)\b", r"\1 went too close"),
    (r"\bcut(?:ting)?\s+it\s+(?:a\s+(?:bit|little|touch|lot)\s+|really\s+|very\s+|pretty\s+|much\s+|even\s+|way\s+)?"
     r"(?:fine|finer|close|closer)\b",
     "closer"),
    (r"\b(you|robot)\s+(?:practically\s+|basically\s+|almost\s+|nearly\s+|just\s+)?(?:circled|orbited)\b",
     r"\1 went too wide around"),
    (r"\b(?:shave|shaving|shaved|trim|trimming|trimmed)\s+(?:a\s+(?:bit|little|touch|few\s+\w+)\s+|some\s+)?"
     r"(?:off|the\s+corner|the\s+turn|the\s+detour|the\s+curve)\b", "closer"),
    (r"\btighten(?:ing|ed)?(?:\s+up)?(?=\s+(?:(?:the|your|that|this)\s+(?:turn|line|curve|corner|gap|path|route|arc"
     r"|loop|swing)|a\s+(?:little|bit|touch)|by|past)\b)", "tighter"),
    # drifting towards it approaches; told of the last run, it went close
    (r"\b(?:drift|drifting|veer|veering|wander|wandering|stray|straying|lean|leaning|head|heading)\s+(?:over\s+|off\s+)?"
     r"(?:towards|toward)\b", "approach"),
    (r"\b(?:drifted|veered|wandered|strayed|leaned|headed)\s+(?:over\s+|off\s+)?(?:towards|toward)\b", "went close to"),
    (r"\bup\s+close\b", "close"),
    (r"\brub\s+(?:shoulders|elbows)\b", "brush"),
    # distance and care
    (r"\bwithin\s+(?:an\s+|a\s+)?(?:arm'?s?\s+)?(?:reach|length|touching\s+distance)\s+of\b", "near"),
    (r"\barm'?s?\s+length\b", "distance"),
    (r"\bcan(?:no|')?t\s+be\s+too\s+(?:careful|cautious)\b|\bcan\s+never\s+be\s+too\s+(?:careful|cautious)\b",
     "be careful"),
    (r"\b(?:steer|steering|steered|swerve|swerving|swerved|veer|veering|veered|detouring)\s+"
     r"(?:around|round|away\s+from)\b", "avoiding"),
    # "detour" as a verb; "an enormous detour around it" is a noun, and complaints read it so
    (r"\b(to|you|please|just|and|then|can|could|should|will|would|must|don't|never|always)\s+detour\s+"
     r"(?:around|round|away\s+from)\b", r"\1 avoiding"),
    (r"^\s*detour\s+(?:around|round|away\s+from)\b", "avoiding"),
    (r"\b(?:go|going|take\s+it|taking\s+it)\s+easy(?=\s+(?:around|round|near|by|past)\b)", "be gentle"),
    (r"\b(?:go|going|take\s+it|taking\s+it)\s+easy\s+(?:on|with)\s+(?=(?:the\s+object|it|him|her|them)\b)",
     "be gentle with "),                                                               # "go easy on the fish tank"
    (r"\b(?:go|going|take\s+it|taking\s+it)\s+easy\s+(?:on|with)\b", "use less"),    # "go easy on the detours"
    (r"\b(?:so\s+|very\s+|really\s+|too\s+)?easy\s+to\s+(?:knock|tip|break|topple|push|bump|damage|scratch|spill|"
     r"upset|startle|hurt|crack|dent)(?:\s+(?:it|him|her|them))?(?:\s+(?:over|down))?\b", "fragile"),
    (r"\b(?:glued|stuck|put|pieced|taped|patched)\s+back\s+together\b", "fragile"),
    # already damaged: it does not matter ("covered in scratches already", "full of dents")
    (r"\b(?:covered\s+in|full\s+of|already\s+(?:has|had|got)|plenty\s+of)\s+(?:old\s+)?(?:scratches|dents|chips|scuffs"
     r"|stains|cracks|marks)(?:\s+already)?\b", "junk"),
    (r"\bgive\s+" + _ANY + r"\s+(?:a\s+)?(?:wide|wider|big|bigger|broad)\s+birth\b", "berth"),   # a common slip
    # a near miss told of the last run ("you missed it by inches", "it was inches from your wheel")
    (r"\b(?:missed|cleared|passed|avoided|dodged)\b(?:\s+[a-z']+){0,4}?\s+by\s+"
     r"(?:a\s+few\s+|mere\s+|only\s+|just\s+)?"
     r"(?:centimetres|centimeters|cm|inches|millimetres|millimeters|mm|a\s+hair'?s?(?:\s+breadth)?|a\s+whisker"
     r"|an\s+inch|a\s+fraction|a\s+hair's\s+width)\b", "near miss"),
    (r"\b(?:was|were|came|got|went|passed|drove)\s+(?:only\s+|just\s+|mere\s+)?(?:inches|centimetres|centimeters"
     r"|millimetres|millimeters|a\s+hair|a\s+whisker)\s+(?:away\s+)?(?:from|off)\b", "near miss"),
    (r"\b(you|robot)\s+(were|was|got|came|went|drove|passed)\s+right\s+on\s+top\s+of\b", r"\1 \2 too close to"),
    (r"\b(?:weighs|weigh|weighing)\s+(?:like\s+|about\s+|over\s+)?(?:a\s+ton|tons|a\s+tonne)\b", "is heavy"),
    (r"\bbuilt\s+like\s+a\s+(?:tank|brick\s+\w+|rock|truck|fortress)\b", "sturdy"),
    (r"\b(?:the\s+)?long\s+way\s+(?:a)?round\b|\b(?:the\s+)?scenic\s+route\b", "detour"),
    (r"\b(?:is|are|was|were|'s|'re|gets|got)\s+(?:totally\s+|quite\s+|completely\s+|well\s+)?used\s+to\s+"
     r"(?:you|robots?|the\s+robot|it|machines|them|being\s+passed)\b", " tame"),
    (r"\b(?:weighs|weighing|weigh)\s+(?:over\s+|more\s+than\s+|about\s+|around\s+|like\s+)?(?:a\s+)?[a-z0-9]+(?:\s+[a-z]+)?\s+"
     r"(?:kilos|kilograms|kg|pounds|lbs|tons|tonnes)\b", "is heavy"),
    (r"\b(?:one|a\s+single|a\s+tiny|the\s+slightest|any)\s+(?:bump|knock|touch|nudge|tap|jolt|wobble|smudge|smear|"
     r"scratch|scuff|splash|drop)\s+(?=and\b|would\b|will\b|could\b|might\b|brings\b|ruins\b|wrecks\b|spoils\b|"
     r"destroys\b|,)", "fragile "),
    # "relax a bit around the glue pot": be less careful there
    (r"\b(?:relax|relaxing|loosen\s+up|chill\s+out)\s+(?:a\s+(?:bit|little|touch|tad)\s+|a\s+little\s+bit\s+)?"
     r"(?=(?:around|round|near|by|with|about|past)\b)", "be less careful "),
    (r"\b(?:bring|brings|bringing|brought)\s+(?:it|them|the\s+whole\s+thing|everything)\s+(?:all\s+)?(?:crashing\s+)?down\b",
     "collapse"),
    # a minimizer: "it's just a suitcase", "they're just barrels", "only an old box" -- it does not matter much
    (r"(?:\b(?:is|are|was|were)|'s|'re)\s+(?:just|only|merely|nothing\s+but)\s+(?!(?:a|an|the|so|too|as|very|about|"
     r"inches|centimetres|centimeters|metres|meters|bit|little|fine|right|there|here|\w+ing|\w+ed)\b)",
     " junk "),
    (r"\b(?:just|only|merely|nothing\s+but)\s+(?:a|an|some)\s+(?!(?:bit|little|touch|tad|hair|few|moment|second|tiny|"
     r"slight|smidge|fraction|foot|metre|meter|inch|step|notch|couple)\b)", "junk "),
    # contact told of the last run
    (r"\b(you|robot)\s+((?:almost|nearly|practically|just\s+about|all\s+but)\s+)?(?:ran|drove|bumped|crashed"
     r"|banged|smashed|plowed|ploughed)\s+(?:right\s+)?(?:into|over)\b(?!\s+to\b)", r"\1 \2hit"),
    (r"\bjust\s+about\s+(?=\w+ed\b|hit\b)", "almost "),
    # what is to become of it: it does not matter
    (r"\b(?:throwing|throw|thrown|threw|chucking|chuck|chucked)(?:\s+" + _ANY + r")?\s+(?:out|away)\b", "junk"),
    (r"\b(?:getting|get|got)\s+rid\s+of\b", "junk"),
    (r"\b(?:being|been|getting|get|to\s+be)\s+scrapped\b", "junk"),
    # a distance said in miles: an order asks for much ("stay miles away"); "gave it a mile" is room
    (r"\b(stay|keep|be|remain|stand|steer)\s+(?:a\s+)?miles?\s+(?=away|clear|back|off|from)\b", r"\1 far "),
    (r"\b(give|gave|giving|given)\s+((?:[a-z']+\s+){0,3}?)a\s+(?:mile|country\s+mile)\b", r"\1 \2a lot of room"),
    # what it cannot sense: it will not get out of the way
    (r"(?:^|\b(?:it|he|she|they|object|and)\s+)(?:can't|cannot|can\s+not|won't|will\s+not|doesn't|does\s+not|couldn't)"
     r"\s+(?:see|hear|notice|spot)\b", " blind "),
    (r"\b(?:sleeps|sleep|slept|sleeping|naps|dozes)\s+(?:right\s+|straight\s+)?through\s+(?:the\s+|any\s+|all\s+)?"
     r"[a-z]+\b", "is unfazed"),
    # what no push can move: "you couldn't knock it over if you tried"
    (r"\b(?:couldn't|could\s+not|wouldn't|would\s+not|can't|cannot)\s+(?:knock|tip|push|topple|move|budge|shift|"
     r"break|dent)\s+(?:" + _ANY + r")?\s*(?:over|down)?\s*(?:if\s+you\s+tried|even\s+if\s+you\s+tried)\b",
     "sturdy"),
    (r"\b(?:couldn't|could\s+not|wouldn't|would\s+not)\s+(?:knock|tip|topple|budge|shift|dent)\s+"
     r"(?:" + _ANY + r")\b(?:\s+(?:over|down))?(?![^.;!?]*\b(?:but|though|yet|nearly|almost)\b)", "sturdy"),
    # what may dash into the path: "they could run out in front of you"
    (r"\b(?:run|runs|dash|dashes|dart|darts|jump|jumps|step|steps|wander|wanders)\s+(?:out\s+)?"
     r"(?:in\s+front\s+of|into\s+the\s+path\s+of|right\s+into|into|across)\s+(?:you|the\s+robot|(?:your|the\s+robot's|"
     r"its)\s+(?:path|way))\b", "unpredictable"),
    # a complaint asked as "what's with ...": why
    (r"\bwhat'?s\s+(?:up\s+)?with\b", "why"),
    # only soft or worthless things inside: "it only has socks in it"
    (r"\b(?:only|just)\s+(?:has|holds|contains|got)\b(?=[a-z' ]*\b(?:in|on)\s+(?:it|them)\b)", "junk"),
    # trust of the robot: used to it ("she trusts it completely"; "trusts nobody" is no such thing)
    (r"\btrust(?:s|ed|ing)?\s+(?=(?:the\s+robot|robots|it|you|machines)\b)", " tame "),
    # room that is there to be used, and minds that do not care: closer is fine
    (r"\b(?:there'?s|there\s+is|you'?ve\s+got|you\s+have)\s+(?:plenty\s+of|lots\s+of|loads\s+of|heaps\s+of)\s+"
     r"(?:room|space)\s+(?=next\s+to|beside|by|around|near)", "closer is fine "),
    (r"\b(fine|okay|ok|happy|alright|good|cool)\s+with\s+(?:a\s+)?(?:close\s+shave|close\s+pass|near\s+miss|tight\s+squeeze)",
     r"\1 with you passing close"),
    # "not as delicate as you think": the comparison's "as" is no break of the clause
    (r"(\bnot|n't)\s+(?:as|so)\s+([a-z]+)\s+as\b", r"\1 \2, as"),
    (r"\b(kept|stayed|went|passed|drove|steered|keeping|staying)\s+(?:a\s+)?miles?\s+"
     r"(?=away|clear|back|off|from|around|round)", r"\1 far "),     # the mood says: told, or "should have"
    # politeness, not excess
    (r"\b(?:would\s+it\s+be|is\s+it|it\s+is|it's)\s+too\s+much\s+to\s+ask\b", "please"),
    (r"\bif\s+it'?s\s+not\s+too\s+much\s+(?:trouble|bother)\b", "please"),
)
# idioms said in other plain words, which the sentence model reads too (``reworded``)
_REWORDED: tuple[tuple[str, str], ...] = (
    (r"\b(stop|quit|stopping|keep|no\s+more)\s+dodging\b", r"\1 avoiding"),   # the robot's dodging, not "he can dodge"
    (r"\bcould(?:n't|\s+not)\s+care\s+less\s+(?=how|if|whether|when|where|about\s+(?:the\s+)?(?:robot|robots|you|it|"
     r"machines|being|distance|gap|space))", "does not mind "),
    (r"\bgive\s+way\s+to\b", "make room for"),
    (r"\b(?:there'?s\s+|there\s+is\s+)?nothing\s+wrong\s+with\b", "it is fine"),
    (r"\byou(?:'re|\s+are)\s+(?:going\s+to|gonna)\s+(knock|hit|bump|tip|topple|run\s+over|run\s+into)\b", r"you almost \1"),
    # "you aren't going to knock the intern over": a prediction that it stands firm
    (r"\byou\s+(?:aren't|are\s+not|'re\s+not|won't|will\s+not)\s+(?:going\s+to\s+|ever\s+)?(?:knock|tip|topple|push)\s+"
     r"(the\s+object|it|him|her|them)\s+(?:over|down)\b", r"\1 is rock solid"),    # "nothing wrong with getting nearer"
    # a thing that cannot take a single scuff is fragile
    (r"\b(?:can't|cannot|can\s+not|mustn't|must\s+not|shouldn't|should\s+not)\s+(?:get|have|take|afford|risk)\s+"
     r"(?:a\s+single|one|any|even\s+one|even\s+a)\s+(?:scuff|scratch|mark|smudge|dent|stain|bump|knock|chip)\b", "is fragile"),
    # what happens if it tears is the reason to be careful ("if a flour sack splits we'll be cleaning for a
    # week"): only with a harm said after it, and never with a shrug ("if you knock it over, who cares")
    (r"^\s*if\s+(?=(?:[a-z']+\s+){0,4}?(?:rips?|split|splits|tears?|breaks?|tips|tip\s+over|knocks?|spills?|topples?|"
     r"bursts?|falls|cracks?|smash(?:es)?|goes\s+over)\b(?=[^.;!?]*\b(?:mess|messy|clean|cleaning|everywhere|all\s+over|"
     r"ruin|ruined|ruins|disaster|hurt|injured|costs?|shatter|shatters|flood|floods|dust|grit|glass|nightmare|trouble|"
     r"furious|pay|weeks?|hours|days|forever|gone|lost|dead)\b)(?![^.;!?]*\b(?:no\s+big\s+deal|who\s+cares|"
     r"doesn't\s+matter|does\s+not\s+matter|no\s+harm|nothing\s+happens|no\s+problem|so\s+what|whatever|meh|"
     r"spares?|plenty\s+more|cheap|fine|okay|ok)\b))", "be careful, if "),
    (r"\bfolded\s+(?:flat|away|up)\b", "secured"),          # "the ironing board is folded flat against the wall"
    (r"\b(?:likes|loves|enjoys|like|love|enjoy)\s+(?:the\s+robot|robots|you|it)\s+(?:coming|passing|going|driving|rolling)\b",
     "is tame"),
    (r"\b(?:(don't|do\s+not|never|(?:i\s+)?(?:don't|do\s+not)\s+want\s+(?:you\s+)?to|why\s+did\s+you|why'd\s+you|"
     r"you\s+shouldn't\s+have|you\s+should\s+not\s+have)\s+)?(?:skip|skipped|drop|dropped|ditch|ditched|lose|cut\s+out|forget)\s+"
     r"(?:the|that|this|your|all\s+the)\s+(?:big\s+|huge\s+|wide\s+)?(?:detours?|swerves?|arcs?|loops?|long\s+way\s+round)\b",
     lambda m: "still make a detour" if m.group(1) else "no detour"),     # "skip the detour around it"
    # what no push moves ("you couldn't knock the object over if you tried"), what cannot hear or see
    (r"\b(?:you\s+)?(?:couldn't|could\s+not)\s+(?:knock|tip|topple|budge|shift|move)\s+(the\s+object|it|him|her|them)"
     r"(?:\s+(?:over|down))?(?:\s+(?:even\s+)?if\s+you\s+tried)?(?![^.;!?]*\b(?:but|though|yet|nearly|almost)\b)",
     r"\1 is rock solid"),
    # after what holds it down, "you can't knock it over" says what it is like, not what not to do;
    # after "but", or with what would happen next ("it would flood the shop"), it forbids
    (r"\b((?:bolted|screwed|nailed|welded|anchored|fixed|glued|cemented|clamped|heavy|solid|sturdy|weighs)\b"
     r"(?:(?!\bbut\b|\bthough\b|\byet\b)[^.;!?])*?)"
     r"\b(?:you\s+)?(?:can't|cannot|can\s+not|won't|will\s+not)\s+(?:knock|tip|topple|push)\s+(the\s+object|it|him|her|"
     r"them)\s+(?:over|down)\b(?![^.;!?]*(?:\bwould\b|\bwill\b|'ll\b|\bfull\s+of\b|\bor\s+else\b))",
     r"\1\2 is rock solid"),
    # "there's no (good) reason (for you) not to": the two negations cancel, for both heads
    (r"\bno\s+(?:good\s+|real\s+)?(?:reason|need|point|excuse|cause)\s+(?:at\s+all\s+|whatsoever\s+)?(?:why\s+)?"
     r"(?:for\s+)?(?:(?:you|it|the\s+robot)\s+)?(?:(?:should|would|could|can)\s+)?not\s+(?:to\s+)?", "reason to "),
    # "can't you go a bit closer?" asks for it
    (r"^\s*(?:can't|cannot|couldn't|could\s+not|won't|wouldn't)\s+you\b(?!\s+see\b)", "can you"),
    (r"^\s*(?:can't|cannot|couldn't|don't)\s+you\s+see\b(?:\s+that\b)?", "look,"),     # "can't you see it's scared?"
    # "why didn't you keep away?" says it should have
    (r"^\s*why\s+(?:(?:didn't|did\s+not)\s+you|did\s+you\s+not)\b", "you should have"),
    (r"^\s*why\s+(?:don't|do\s+not)\s+you\b|^\s*why\s+not\b(?!\s*[?!.,]|\s*$)", "please"),   # a suggestion
    (r"^\s*why\s+(?:can't|cannot|won't|couldn't)\s+you\s+(?:just\s+)?", "please "),   # "why can't you pass nearer?"
    (r"^\s*(?:don't|do\s+not)\s+you\s+think\b", "I think"),       # "don't you think you could get closer?"
    (r"\b(it|he|she|they|object)\s+(?:can't|cannot|can\s+not|won't|will\s+not|doesn't|does\s+not|couldn't)\s+hear\b",
     r"\1 is deaf"),
    (r"\b(it|he|she|they|object)\s+(?:can't|cannot|can\s+not|won't|will\s+not|doesn't|does\s+not|couldn't)\s+see\b",
     r"\1 is blind"),
    (r"\bhard\s+of\s+hearing\b|\bhearing\s+aids?\b", "deaf"),
    # what covers the ears: "wearing ear defenders", "has headphones on"
    (r"(?:\b(?:is|are|was|were)\s+|'s\s+|'re\s+)?\b(?:wearing|wears|wear|has|have|had|got)\s+(?:(?:his|her|their|a\s+pair\s+of|"
     r"big|noise[\s-]cancell?ing)\s+)*(?:ear\s*(?:defenders|plugs|muffs|protectors|protection)|headphones|earphones|"
     r"ear\s*buds|headset)(?:\s+(?:on|in))?\b", " is deaf"),
    # what is not dry yet smudges: "the canvas hasn't dried yet"
    (r"\b(?:hasn't|has\s+not|haven't|have\s+not|isn't|is\s+not|aren't|not)\s+(?:quite\s+|fully\s+|completely\s+)?"
     r"(?:dried|dry|set|cured)(?:\s+(?:yet|out))?\b", " is delicate"),
    (r"\bbroken\s+(?:glass|bottles?|shards?|crockery|tiles)\b", "sharp shards"),     # a hazard, not junk
    # who never leaves its bed stays put
    (r"\b(?:never|rarely|hardly\s+ever|doesn't|does\s+not|won't|will\s+not)\s+(?:even\s+)?(?:gets?|moves?|leaves?|"
     r"stirs?)\s+(?:up\s+)?(?:from|off|out\s+of)?\s*(?:its|his|her|their|the)\s+(?:bed|basket|mat|spot|place|"
     r"cushion|blanket|crate|corner|perch|rock)\b", "stays calm"),
    (r"\b(?:badly|poorly|not\s+well|not\s+very\s+well)[\s-](?:behaved|trained)\b|\b(?:disobedient|unruly)\b", "unpredictable"),
    (r"\b(?:very\s+|really\s+|so\s+)?(?:well[\s-]trained|well[\s-]behaved|obedient)\b", "tame"),
    (r"\b(?:can't|cannot|can\s+not|won't|will\s+not|doesn't|does\s+not|couldn't)\s+hear\s+(?:you|the\s+robot|it)\b",
     "is deaf"),
    # "it can't get out or get hurt": the clause cut at "or" keeps its negation for both verbs
    (r"\b(can't|cannot|won't|couldn't)\s+((?:get|climb|jump|break)\s+out|escape|move|reach\s+you)\s*,\s+"
     r"(get\s+hurt|be\s+hurt|get\s+out|escape|get\s+loose|bite|scratch)\b", r"\1 \2, \1 \3"),
    # a load in the arms, and no trouble with robots
    (r"\b(carrying|holding|lugging|hauling|balancing)\s+(?:a\s+|an\s+|some\s+)?(?:really\s+|very\s+)?heavy\b",
     r"\1 an unwieldy"),
    (r"\b(carrying|holding|lugging|balancing)\s+(?:a|an)\s+(?:full\s+|big\s+|loaded\s+|overflowing\s+)?"
     r"(?:tray|stack|pile|armful|box|bucket|pail|jug|bowl|basket|crate)\s+(?:full\s+)?of\b", r"\1 an unwieldy load of"),
    (r"\b(carrying|holding|lugging|balancing)\s+(?:a|an)\s+full\s+(?=[a-z]+\b)", r"\1 an unwieldy "),
    (r"\b(?:doesn't|does\s+not|don't|do\s+not|wouldn't|won't)\s+want\s+to\s+(spill|drop|break|wake|upset|trip|fall|tip|"
     r"damage|hurt|scratch|knock)\b", r"is afraid to \1"),     # "a bucket of milk he doesn't want to spill"
    (r"\b(?:isn't|is\s+not|aren't|are\s+not|'s\s+not|'re\s+not)\s+(?:at\s+all\s+|really\s+|very\s+|so\s+)?(?:fine|ok|"
     r"okay|happy|comfortable|relaxed|cool|experienced|familiar|used)\s+(?:with|around|to)\s+(?:robots?|the\s+robot|you|"
     r"machines)\b(?:\s+at\s+all)?", " is nervous"),
    (r"\b(?:is|are|'s|'re)\s+(?:totally\s+|perfectly\s+|quite\s+|very\s+|really\s+|so\s+)?(?:fine|ok|okay|happy|"
     r"comfortable|relaxed|cool|experienced|familiar|great|good)\s+(?:with|around)\s+(?:robots?|the\s+robot|you|machines)\b",
     " tame"),
    # a body part that hurts makes its owner frail, and "back" there is no direction
    (r"\b(?:bad|sore|weak|dodgy|gammy|stiff|injured|broken|new|fake|replaced)\s+(back|hips?|knees?|legs?|ankles?|"
     r"feet|foot|shoulders?|wrists?|arms?|heart|neck)\b", "frail body"),
    (r"\bso\s+much\s+as\b", "even"),      # "if you so much as touch it"
    # work that took long to make, and work not finished, is easily spoilt
    (r"\btook\s+(?:\w+\s+)?(?:weeks|days|hours|months|ages|forever|years)\s+to\s+(?:set\s+up|build|make|assemble|"
     r"arrange|finish|stack|put\s+together|paint|carve)\b", "is precious"),
    (r"\b(?:half[\s,-]+(?:finished|built|done|made|sewn)|unfinished|work\s+in\s+progress)\b", "delicate"),
    (r"\bnowhere\s+near\s+as\b", "not as"),      # "nowhere near as fragile as you think"
    # "it was nowhere near you and you still swerved"; not "nowhere near enough room"
    (r"\bnowhere\s+near\b(?!\s+(?:enough|as|so|careful|the\s+(?:room|space|distance|gap)))", "far from"),
    # "you left half the warehouse between you and it", "leave it half the quay": a lot of room
    (r"\b(leave|left|leaving|give|gave|giving|keep|kept|keeping)\s+((?:the\s+object|him|her|it|them)\s+)?half\s+(?:the|a)\s+"
     r"(?!time\b|way\b|chance\b)[a-z]+\b", r"\1 \2lots of room"),
    (r"\b(?:onto|on|over|into)\s+(?:someone's|somebody's|anyone's|your|my|his|her|their|people's|a\s+\w+'s)\s+"
     r"(?:foot|feet|toes?|hands?|fingers?|legs?|head|face)\b", "and hurt someone"),    # "could roll onto someone's foot"
    # what cannot be had again, what is centuries old, what comes without warning
    (r"\b(?:one\s+of\s+a\s+kind|pride\s+and\s+joy)\b", "irreplaceable"),
    (r"\b(?:(?:\d\s*)?\d\d\d+|(?:a|one|two|three|four|five|several|a\s+few)\s+hundred|hundreds\s+of|centuries)\s+"
     r"years?\s+old\b|\bcenturies\s+old\b", "antique"),
    (r"\b(?:without\s+(?:any\s+|a\s+|much\s+)?warning|out\s+of\s+nowhere)\b", "in an unpredictable way"),
    # what sticks out reaches further than the obstacle seems to ("further than it looks" is its reach)
    (r"\b(?:sticks|sticking|stick|pokes|poking|juts|jutting)\s+out(?:\s+(?:a\s+lot\s+)?(?:further|farther|more)"
     r"\s+than\s+(?:it\s+looks|it\s+seems|you\s+think|you'd\s+think|you\s+would\s+think))?", "protrudes"),
    # who had to get out of the robot's way was nearly hit
    (r"\bhad\s+to\s+(?:step|move|jump|leap|dodge|duck|get|scramble|hop|squeeze)\s+(?:aside|out\s+of\s+(?:the|your|its)"
     r"\s+way|back|away|sideways)\b", "was almost hit"),
    # who will not notice the robot until it is there is startled by it; "won't even notice if
    # you pass closer" says the opposite and keeps its words
    (r"\b(?:won't|will\s+not|wouldn't|would\s+not|doesn't|does\s+not|didn't|might\s+not|may\s+not)\s+"
     r"(?:even\s+)?notice\s+(?:you|the\s+robot|it)\s+(?:coming|approaching|until)\b(?!\s+(?:closer|nearer))",
     "is blind to the robot"),
    (r"\bfazes\b", "bothers"), (r"\bfazed\b", "bothered"), (r"\bfaze\b", "bother"),    # "a robot won't faze him"
)
_COMPILED = tuple((re.compile(p), word) for p, word in _IDIOMS)
_COMPILED_REWORDED = tuple((re.compile(p, re.IGNORECASE), word) for p, word in _REWORDED)


def reworded(text: str) -> str:
    """The clause with the idioms of ``_REWORDED`` said in other words (its case kept elsewhere)."""
    text = text.replace("\u2019", "'")
    for pattern, word in _COMPILED_REWORDED:
        text = pattern.sub(word, text)
    return text


def plain(text: str) -> str:
    """The lower-case clause with its idioms said as the one word each means."""
    low = reworded(text).lower()
    for pattern, word in _COMPILED:
        low = pattern.sub(word, low)
    return low
