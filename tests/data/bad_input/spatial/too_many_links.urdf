<?xml version="1.0"?>
<!-- 1100 links: more than the 1024 varplan supports. -->
<robot name="too_many">
  <link name="l0"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <link name="l6"/>
  <link name="l7"/>
  <link name="l8"/>
  <link name="l9"/>
  <link name="l10"/>
  <link name="l11"/>
  <link name="l12"/>
  <link name="l13"/>
  <link name="l14"/>
  <link name="l15"/>
  <link name="l16"/>
  <link name="l17"/>
  <link name="l18"/>
  <link name="l19"/>
  <link name="l20"/>
  <link name="l21"/>
  <link name="l22"/>
  <link name="l23"/>
  <link name="l24"/>
  <link name="l25"/>
  <link name="l26"/>
  <link name="l27"/>
  <link name="l28"/>
  <link name="l29"/>
  <link name="l30"/>
  <link name="l31"/>
  <link name="l32"/>
  <link name="l33"/>
  <link name="l34"/>
  <link name="l35"/>
  <link name="l36"/>
  <link name="l37"/>
  <link name="l38"/>
  <link name="l39"/>
  <link name="l40"/>
  <link name="l41"/>
  <link name="l42"/>
  <link name="l43"/>
  <link name="l44"/>
  <link name="l45"/>
  <link name="l46"/>
  <link name="l47"/>
  <link name="l48"/>
  <link name="l49"/>
  <link name="l50"/>
  <link name="l51"/>
  <link name="l52"/>
  <link name="l53"/>
  <link name="l54"/>
  <link name="l55"/>
  <link name="l56"/>
  <link name="l57"/>
  <link name="l58"/>
  <link name="l59"/>
  <link name="l60"/>
  <link name="l61"/>
  <link name="l62"/>
  <link name="l63"/>
  <link name="l64"/>
  <link name="l65"/>
  <link name="l66"/>
  <link name="l67"/>
  <link name="l68"/>
  <link name="l69"/>
  <link name="l70"/>
  <link name="l71"/>
  <link name="l72"/>
  <link name="l73"/>
  <link name="l74"/>
  <link name="l75"/>
  <link name="l76"/>
  <link name="l77"/>
  <link name="l78"/>
  <link name="l79"/>
  <link name="l80"/>
  <link name="l81"/>
  <link name="l82"/>
  <link name="l83"/>
  <link name="l84"/>
  <link name="l85"/>
  <link name="l86"/>
  <link name="l87"/>
  <link name="l88"/>
  <link name="l89"/>
  <link name="l90"/>
  <link name="l91"/>
  <link name="l92"/>
  <link name="l93"/>
  <link name="l94"/>
  <link name="l95"/>
  <link name="l96"/>
  <link name="l97"/>
  <link name="l98"/>
  <link name="l99"/>
  <link name="l100"/>
  <link name="l101"/>
  <link name="l102"/>
  <link name="l103"/>
  <link name="l104"/>
  <link name="l105"/>
  <link name="l106"/>
  <link name="l107"/>
  <link name="l108"/>
  <link name="l109"/>
  <link name="l110"/>
  <link name="l111"/>
  <link name="l112"/>
  <link name="l113"/>
  <link name="l114"/>
  <link name="l115"/>
  <link name="l116"/>
  <link name="l117"/>
  <link name="l118"/>
  <link name="l119"/>
  <link name="l120"/>
  <link name="l121"/>
  <link name="l122"/>
  <link name="l123"/>
  <link name="l124"/>
  <link name="l125"/>
  <link name="l126"/>
  <link name="l127"/>
  <link name="l128"/>
  <link name="l129"/>
  <link name="l130"/>
  <link name="l131"/>
  <link name="l132"/>
  <link name="l133"/>
  <link name="l134"/>
  <link name="l135"/>
  <link name="l136"/>
  <link name="l137"/>
  <link name="l138"/>
  <link name="l139"/>
  <link name="l140"/>
  <link name="l141"/>
  <link name="l142"/>
  <link name="l143"/>
  <link name="l144"/>
  <link name="l145"/>
  <link name="l146"/>
  <link name="l147"/>
  <link name="l148"/>
  <link name="l149"/>
  <link name="l150"/>
  <link name="l151"/>
  <link name="l152"/>
  <link name="l153"/>
  <link name="l154"/>
  <link name="l155"/>
  <link name="l156"/>
  <link name="l157"/>
  <link name="l158"/>
  <link name="l159"/>
  <link name="l160"/>
  <link name="l161"/>
  <link name="l162"/>
  <link name="l163"/>
  <link name="l164"/>
  <link name="l165"/>
  <link name="l166"/>
  <link name="l167"/>
  <link name="l168"/>
  <link name="l169"/>
  <link name="l170"/>
  <link name="l171"/>
  <link name="l172"/>
  <link name="l173"/>
  <link name="l174"/>
  <link name="l175"/>
  <link name="l176"/>
  <link name="l177"/>
  <link name="l178"/>
  <link name="l179"/>
  <link name="l180"/>
  <link name="l181"/>
  <link name="l182"/>
  <link name="l183"/>
  <link name="l184"/>
  <link name="l185"/>
  <link name="l186"/>
  <link name="l187"/>
  <link name="l188"/>
  <link name="l189"/>
  <link name="l190"/>
  <link name="l191"/>
  <link name="l192"/>
  <link name="l193"/>
  <link name="l194"/>
  <link name="l195"/>
  <link name="l196"/>
  <link name="l197"/>
  <link name="l198"/>
  <link name="l199"/>
  <link name="l200"/>
  <link name="l201"/>
  <link name="l202"/>
  <link name="l203"/>
  <link name="l204"/>
  <link name="l205"/>
  <link name="l206"/>
  <link name="l207"/>
  <link name="l208"/>
  <link name="l209"/>
  <link name="l210"/>
  <link name="l211"/>
  <link name="l212"/>
  <link name="l213"/>
  <link name="l214"/>
  <link name="l215"/>
  <link name="l216"/>
  <link name="l217"/>
  <link name="l218"/>
  <link name="l219"/>
  <link name="l220"/>
  <link name="l221"/>
  <link name="l222"/>
  <link name="l223"/>
  <link name="l224"/>
  <link name="l225"/>
  <link name="l226"/>
  <link name="l227"/>
  <link name="l228"/>
  <link name="l229"/>
  <link name="l230"/>
  <link name="l231"/>
  <link name="l232"/>
  <link name="l233"/>
  <link name="l234"/>
  <link name="l235"/>
  <link name="l236"/>
  <link name="l237"/>
  <link name="l238"/>
  <link name="l239"/>
  <link name="l240"/>
  <link name="l241"/>
  <link name="l242"/>
  <link name="l243"/>
  <link name="l244"/>
  <link name="l245"/>
  <link name="l246"/>
  <link name="l247"/>
  <link name="l248"/>
  <link name="l249"/>
  <link name="l250"/>
  <link name="l251"/>
  <link name="l252"/>
  <link name="l253"/>
  <link name="l254"/>
  <link name="l255"/>
  <link name="l256"/>
  <link name="l257"/>
  <link name="l258"/>
  <link name="l259"/>
  <link name="l260"/>
  <link name="l261"/>
  <link name="l262"/>
  <link name="l263"/>
  <link name="l264"/>
  <link name="l265"/>
  <link name="l266"/>
  <link name="l267"/>
  <link name="l268"/>
  <link name="l269"/>
  <link name="l270"/>
  <link name="l271"/>
  <link name="l272"/>
  <link name="l273"/>
  <link name="l274"/>
  <link name="l275"/>
  <link name="l276"/>
  <link name="l277"/>
  <link name="l278"/>
  <link name="l279"/>
  <link name="l280"/>
  <link name="l281"/>
  <link name="l282"/>
  <link name="l283"/>
  <link name="l284"/>
  <link name="l285"/>
  <link name="l286"/>
  <link name="l287"/>
  <link name="l288"/>
  <link name="l289"/>
  <link name="l290"/>
  <link name="l291"/>
  <link name="l292"/>
  <link name="l293"/>
  <link name="l294"/>
  <link name="l295"/>
  <link name="l296"/>
  <link name="l297"/>
  <link name="l298"/>
  <link name="l299"/>
  <link name="l300"/>
  <link name="l301"/>
  <link name="l302"/>
  <link name="l303"/>
  <link name="l304"/>
  <link name="l305"/>
  <link name="l306"/>
  <link name="l307"/>
  <link name="l308"/>
  <link name="l309"/>
  <link name="l310"/>
  <link name="l311"/>
  <link name="l312"/>
  <link name="l313"/>
  <link name="l314"/>
  <link name="l315"/>
  <link name="l316"/>
  <link name="l317"/>
  <link name="l318"/>
  <link name="l319"/>
  <link name="l320"/>
  <link name="l321"/>
  <link name="l322"/>
  <link name="l323"/>
  <link name="l324"/>
  <link name="l325"/>
  <link name="l326"/>
  <link name="l327"/>
  <link name="l328"/>
  <link name="l329"/>
  <link name="l330"/>
  <link name="l331"/>
  <link name="l332"/>
  <link name="l333"/>
  <link name="l334"/>
  <link name="l335"/>
  <link name="l336"/>
  <link name="l337"/>
  <link name="l338"/>
  <link name="l339"/>
  <link name="l340"/>
  <link name="l341"/>
  <link name="l342"/>
  <link name="l343"/>
  <link name="l344"/>
  <link name="l345"/>
  <link name="l346"/>
  <link name="l347"/>
  <link name="l348"/>
  <link name="l349"/>
  <link name="l350"/>
  <link name="l351"/>
  <link name="l352"/>
  <link name="l353"/>
  <link name="l354"/>
  <link name="l355"/>
  <link name="l356"/>
  <link name="l357"/>
  <link name="l358"/>
  <link name="l359"/>
  <link name="l360"/>
  <link name="l361"/>
  <link name="l362"/>
  <link name="l363"/>
  <link name="l364"/>
  <link name="l365"/>
  <link name="l366"/>
  <link name="l367"/>
  <link name="l368"/>
  <link name="l369"/>
  <link name="l370"/>
  <link name="l371"/>
  <link name="l372"/>
  <link name="l373"/>
  <link name="l374"/>
  <link name="l375"/>
  <link name="l376"/>
  <link name="l377"/>
  <link name="l378"/>
  <link name="l379"/>
  <link name="l380"/>
  <link name="l381"/>
  <link name="l382"/>
  <link name="l383"/>
  <link name="l384"/>
  <link name="l385"/>
  <link name="l386"/>
  <link name="l387"/>
  <link name="l388"/>
  <link name="l389"/>
  <link name="l390"/>
  <link name="l391"/>
  <link name="l392"/>
  <link name="l393"/>
  <link name="l394"/>
  <link name="l395"/>
  <link name="l396"/>
  <link name="l397"/>
  <link name="l398"/>
  <link name="l399"/>
  <link name="l400"/>
  <link name="l401"/>
  <link name="l402"/>
  <link name="l403"/>
  <link name="l404"/>
  <link name="l405"/>
  <link name="l406"/>
  <link name="l407"/>
  <link name="l408"/>
  <link name="l409"/>
  <link name="l410"/>
  <link name="l411"/>
  <link name="l412"/>
  <link name="l413"/>
  <link name="l414"/>
  <link name="l415"/>
  <link name="l416"/>
  <link name="l417"/>
  <link name="l418"/>
  <link name="l419"/>
  <link name="l420"/>
  <link name="l421"/>
  <link name="l422"/>
  <link name="l423"/>
  <link name="l424"/>
  <link name="l425"/>
  <link name="l426"/>
  <link name="l427"/>
  <link name="l428"/>
  <link name="l429"/>
  <link name="l430"/>
  <link name="l431"/>
  <link name="l432"/>
  <link name="l433"/>
  <link name="l434"/>
  <link name="l435"/>
  <link name="l436"/>
  <link name="l437"/>
  <link name="l438"/>
  <link name="l439"/>
  <link name="l440"/>
  <link name="l441"/>
  <link name="l442"/>
  <link name="l443"/>
  <link name="l444"/>
  <link name="l445"/>
  <link name="l446"/>
  <link name="l447"/>
  <link name="l448"/>
  <link name="l449"/>
  <link name="l450"/>
  <link name="l451"/>
  <link name="l452"/>
  <link name="l453"/>
  <link name="l454"/>
  <link name="l455"/>
  <link name="l456"/>
  <link name="l457"/>
  <link name="l458"/>
  <link name="l459"/>
  <link name="l460"/>
  <link name="l461"/>
  <link name="l462"/>
  <link name="l463"/>
  <link name="l464"/>
  <link name="l465"/>
  <link name="l466"/>
  <link name="l467"/>
  <link name="l468"/>
  <link name="l469"/>
  <link name="l470"/>
  <link name="l471"/>
  <link name="l472"/>
  <link name="l473"/>
  <link name="l474"/>
  <link name="l475"/>
  <link name="l476"/>
  <link name="l477"/>
  <link name="l478"/>
  <link name="l479"/>
  <link name="l480"/>
  <link name="l481"/>
  <link name="l482"/>
  <link name="l483"/>
  <link name="l484"/>
  <link name="l485"/>
  <link name="l486"/>
  <link name="l487"/>
  <link name="l488"/>
  <link name="l489"/>
  <link name="l490"/>
  <link name="l491"/>
  <link name="l492"/>
  <link name="l493"/>
  <link name="l494"/>
  <link name="l495"/>
  <link name="l496"/>
  <link name="l497"/>
  <link name="l498"/>
  <link name="l499"/>
  <link name="l500"/>
  <link name="l501"/>
  <link name="l502"/>
  <link name="l503"/>
  <link name="l504"/>
  <link name="l505"/>
  <link name="l506"/>
  <link name="l507"/>
  <link name="l508"/>
  <link name="l509"/>
  <link name="l510"/>
  <link name="l511"/>
  <link name="l512"/>
  <link name="l513"/>
  <link name="l514"/>
  <link name="l515"/>
  <link name="l516"/>
  <link name="l517"/>
  <link name="l518"/>
  <link name="l519"/>
  <link name="l520"/>
  <link name="l521"/>
  <link name="l522"/>
  <link name="l523"/>
  <link name="l524"/>
  <link name="l525"/>
  <link name="l526"/>
  <link name="l527"/>
  <link name="l528"/>
  <link name="l529"/>
  <link name="l530"/>
  <link name="l531"/>
  <link name="l532"/>
  <link name="l533"/>
  <link name="l534"/>
  <link name="l535"/>
  <link name="l536"/>
  <link name="l537"/>
  <link name="l538"/>
  <link name="l539"/>
  <link name="l540"/>
  <link name="l541"/>
  <link name="l542"/>
  <link name="l543"/>
  <link name="l544"/>
  <link name="l545"/>
  <link name="l546"/>
  <link name="l547"/>
  <link name="l548"/>
  <link name="l549"/>
  <link name="l550"/>
  <link name="l551"/>
  <link name="l552"/>
  <link name="l553"/>
  <link name="l554"/>
  <link name="l555"/>
  <link name="l556"/>
  <link name="l557"/>
  <link name="l558"/>
  <link name="l559"/>
  <link name="l560"/>
  <link name="l561"/>
  <link name="l562"/>
  <link name="l563"/>
  <link name="l564"/>
  <link name="l565"/>
  <link name="l566"/>
  <link name="l567"/>
  <link name="l568"/>
  <link name="l569"/>
  <link name="l570"/>
  <link name="l571"/>
  <link name="l572"/>
  <link name="l573"/>
  <link name="l574"/>
  <link name="l575"/>
  <link name="l576"/>
  <link name="l577"/>
  <link name="l578"/>
  <link name="l579"/>
  <link name="l580"/>
  <link name="l581"/>
  <link name="l582"/>
  <link name="l583"/>
  <link name="l584"/>
  <link name="l585"/>
  <link name="l586"/>
  <link name="l587"/>
  <link name="l588"/>
  <link name="l589"/>
  <link name="l590"/>
  <link name="l591"/>
  <link name="l592"/>
  <link name="l593"/>
  <link name="l594"/>
  <link name="l595"/>
  <link name="l596"/>
  <link name="l597"/>
  <link name="l598"/>
  <link name="l599"/>
  <link name="l600"/>
  <link name="l601"/>
  <link name="l602"/>
  <link name="l603"/>
  <link name="l604"/>
  <link name="l605"/>
  <link name="l606"/>
  <link name="l607"/>
  <link name="l608"/>
  <link name="l609"/>
  <link name="l610"/>
  <link name="l611"/>
  <link name="l612"/>
  <link name="l613"/>
  <link name="l614"/>
  <link name="l615"/>
  <link name="l616"/>
  <link name="l617"/>
  <link name="l618"/>
  <link name="l619"/>
  <link name="l620"/>
  <link name="l621"/>
  <link name="l622"/>
  <link name="l623"/>
  <link name="l624"/>
  <link name="l625"/>
  <link name="l626"/>
  <link name="l627"/>
  <link name="l628"/>
  <link name="l629"/>
  <link name="l630"/>
  <link name="l631"/>
  <link name="l632"/>
  <link name="l633"/>
  <link name="l634"/>
  <link name="l635"/>
  <link name="l636"/>
  <link name="l637"/>
  <link name="l638"/>
  <link name="l639"/>
  <link name="l640"/>
  <link name="l641"/>
  <link name="l642"/>
  <link name="l643"/>
  <link name="l644"/>
  <link name="l645"/>
  <link name="l646"/>
  <link name="l647"/>
  <link name="l648"/>
  <link name="l649"/>
  <link name="l650"/>
  <link name="l651"/>
  <link name="l652"/>
  <link name="l653"/>
  <link name="l654"/>
  <link name="l655"/>
  <link name="l656"/>
  <link name="l657"/>
  <link name="l658"/>
  <link name="l659"/>
  <link name="l660"/>
  <link name="l661"/>
  <link name="l662"/>
  <link name="l663"/>
  <link name="l664"/>
  <link name="l665"/>
  <link name="l666"/>
  <link name="l667"/>
  <link name="l668"/>
  <link name="l669"/>
  <link name="l670"/>
  <link name="l671"/>
  <link name="l672"/>
  <link name="l673"/>
  <link name="l674"/>
  <link name="l675"/>
  <link name="l676"/>
  <link name="l677"/>
  <link name="l678"/>
  <link name="l679"/>
  <link name="l680"/>
  <link name="l681"/>
  <link name="l682"/>
  <link name="l683"/>
  <link name="l684"/>
  <link name="l685"/>
  <link name="l686"/>
  <link name="l687"/>
  <link name="l688"/>
  <link name="l689"/>
  <link name="l690"/>
  <link name="l691"/>
  <link name="l692"/>
  <link name="l693"/>
  <link name="l694"/>
  <link name="l695"/>
  <link name="l696"/>
  <link name="l697"/>
  <link name="l698"/>
  <link name="l699"/>
  <link name="l700"/>
  <link name="l701"/>
  <link name="l702"/>
  <link name="l703"/>
  <link name="l704"/>
  <link name="l705"/>
  <link name="l706"/>
  <link name="l707"/>
  <link name="l708"/>
  <link name="l709"/>
  <link name="l710"/>
  <link name="l711"/>
  <link name="l712"/>
  <link name="l713"/>
  <link name="l714"/>
  <link name="l715"/>
  <link name="l716"/>
  <link name="l717"/>
  <link name="l718"/>
  <link name="l719"/>
  <link name="l720"/>
  <link name="l721"/>
  <link name="l722"/>
  <link name="l723"/>
  <link name="l724"/>
  <link name="l725"/>
  <link name="l726"/>
  <link name="l727"/>
  <link name="l728"/>
  <link name="l729"/>
  <link name="l730"/>
  <link name="l731"/>
  <link name="l732"/>
  <link name="l733"/>
  <link name="l734"/>
  <link name="l735"/>
  <link name="l736"/>
  <link name="l737"/>
  <link name="l738"/>
  <link name="l739"/>
  <link name="l740"/>
  <link name="l741"/>
  <link name="l742"/>
  <link name="l743"/>
  <link name="l744"/>
  <link name="l745"/>
  <link name="l746"/>
  <link name="l747"/>
  <link name="l748"/>
  <link name="l749"/>
  <link name="l750"/>
  <link name="l751"/>
  <link name="l752"/>
  <link name="l753"/>
  <link name="l754"/>
  <link name="l755"/>
  <link name="l756"/>
  <link name="l757"/>
  <link name="l758"/>
  <link name="l759"/>
  <link name="l760"/>
  <link name="l761"/>
  <link name="l762"/>
  <link name="l763"/>
  <link name="l764"/>
  <link name="l765"/>
  <link name="l766"/>
  <link name="l767"/>
  <link name="l768"/>
  <link name="l769"/>
  <link name="l770"/>
  <link name="l771"/>
  <link name="l772"/>
  <link name="l773"/>
  <link name="l774"/>
  <link name="l775"/>
  <link name="l776"/>
  <link name="l777"/>
  <link name="l778"/>
  <link name="l779"/>
  <link name="l780"/>
  <link name="l781"/>
  <link name="l782"/>
  <link name="l783"/>
  <link name="l784"/>
  <link name="l785"/>
  <link name="l786"/>
  <link name="l787"/>
  <link name="l788"/>
  <link name="l789"/>
  <link name="l790"/>
  <link name="l791"/>
  <link name="l792"/>
  <link name="l793"/>
  <link name="l794"/>
  <link name="l795"/>
  <link name="l796"/>
  <link name="l797"/>
  <link name="l798"/>
  <link name="l799"/>
  <link name="l800"/>
  <link name="l801"/>
  <link name="l802"/>
  <link name="l803"/>
  <link name="l804"/>
  <link name="l805"/>
  <link name="l806"/>
  <link name="l807"/>
  <link name="l808"/>
  <link name="l809"/>
  <link name="l810"/>
  <link name="l811"/>
  <link name="l812"/>
  <link name="l813"/>
  <link name="l814"/>
  <link name="l815"/>
  <link name="l816"/>
  <link name="l817"/>
  <link name="l818"/>
  <link name="l819"/>
  <link name="l820"/>
  <link name="l821"/>
  <link name="l822"/>
  <link name="l823"/>
  <link name="l824"/>
  <link name="l825"/>
  <link name="l826"/>
  <link name="l827"/>
  <link name="l828"/>
  <link name="l829"/>
  <link name="l830"/>
  <link name="l831"/>
  <link name="l832"/>
  <link name="l833"/>
  <link name="l834"/>
  <link name="l835"/>
  <link name="l836"/>
  <link name="l837"/>
  <link name="l838"/>
  <link name="l839"/>
  <link name="l840"/>
  <link name="l841"/>
  <link name="l842"/>
  <link name="l843"/>
  <link name="l844"/>
  <link name="l845"/>
  <link name="l846"/>
  <link name="l847"/>
  <link name="l848"/>
  <link name="l849"/>
  <link name="l850"/>
  <link name="l851"/>
  <link name="l852"/>
  <link name="l853"/>
  <link name="l854"/>
  <link name="l855"/>
  <link name="l856"/>
  <link name="l857"/>
  <link name="l858"/>
  <link name="l859"/>
  <link name="l860"/>
  <link name="l861"/>
  <link name="l862"/>
  <link name="l863"/>
  <link name="l864"/>
  <link name="l865"/>
  <link name="l866"/>
  <link name="l867"/>
  <link name="l868"/>
  <link name="l869"/>
  <link name="l870"/>
  <link name="l871"/>
  <link name="l872"/>
  <link name="l873"/>
  <link name="l874"/>
  <link name="l875"/>
  <link name="l876"/>
  <link name="l877"/>
  <link name="l878"/>
  <link name="l879"/>
  <link name="l880"/>
  <link name="l881"/>
  <link name="l882"/>
  <link name="l883"/>
  <link name="l884"/>
  <link name="l885"/>
  <link name="l886"/>
  <link name="l887"/>
  <link name="l888"/>
  <link name="l889"/>
  <link name="l890"/>
  <link name="l891"/>
  <link name="l892"/>
  <link name="l893"/>
  <link name="l894"/>
  <link name="l895"/>
  <link name="l896"/>
  <link name="l897"/>
  <link name="l898"/>
  <link name="l899"/>
  <link name="l900"/>
  <link name="l901"/>
  <link name="l902"/>
  <link name="l903"/>
  <link name="l904"/>
  <link name="l905"/>
  <link name="l906"/>
  <link name="l907"/>
  <link name="l908"/>
  <link name="l909"/>
  <link name="l910"/>
  <link name="l911"/>
  <link name="l912"/>
  <link name="l913"/>
  <link name="l914"/>
  <link name="l915"/>
  <link name="l916"/>
  <link name="l917"/>
  <link name="l918"/>
  <link name="l919"/>
  <link name="l920"/>
  <link name="l921"/>
  <link name="l922"/>
  <link name="l923"/>
  <link name="l924"/>
  <link name="l925"/>
  <link name="l926"/>
  <link name="l927"/>
  <link name="l928"/>
  <link name="l929"/>
  <link name="l930"/>
  <link name="l931"/>
  <link name="l932"/>
  <link name="l933"/>
  <link name="l934"/>
  <link name="l935"/>
  <link name="l936"/>
  <link name="l937"/>
  <link name="l938"/>
  <link name="l939"/>
  <link name="l940"/>
  <link name="l941"/>
  <link name="l942"/>
  <link name="l943"/>
  <link name="l944"/>
  <link name="l945"/>
  <link name="l946"/>
  <link name="l947"/>
  <link name="l948"/>
  <link name="l949"/>
  <link name="l950"/>
  <link name="l951"/>
  <link name="l952"/>
  <link name="l953"/>
  <link name="l954"/>
  <link name="l955"/>
  <link name="l956"/>
  <link name="l957"/>
  <link name="l958"/>
  <link name="l959"/>
  <link name="l960"/>
  <link name="l961"/>
  <link name="l962"/>
  <link name="l963"/>
  <link name="l964"/>
  <link name="l965"/>
  <link name="l966"/>
  <link name="l967"/>
  <link name="l968"/>
  <link name="l969"/>
  <link name="l970"/>
  <link name="l971"/>
  <link name="l972"/>
  <link name="l973"/>
  <link name="l974"/>
  <link name="l975"/>
  <link name="l976"/>
  <link name="l977"/>
  <link name="l978"/>
  <link name="l979"/>
  <link name="l980"/>
  <link name="l981"/>
  <link name="l982"/>
  <link name="l983"/>
  <link name="l984"/>
  <link name="l985"/>
  <link name="l986"/>
  <link name="l987"/>
  <link name="l988"/>
  <link name="l989"/>
  <link name="l990"/>
  <link name="l991"/>
  <link name="l992"/>
  <link name="l993"/>
  <link name="l994"/>
  <link name="l995"/>
  <link name="l996"/>
  <link name="l997"/>
  <link name="l998"/>
  <link name="l999"/>
  <link name="l1000"/>
  <link name="l1001"/>
  <link name="l1002"/>
  <link name="l1003"/>
  <link name="l1004"/>
  <link name="l1005"/>
  <link name="l1006"/>
  <link name="l1007"/>
  <link name="l1008"/>
  <link name="l1009"/>
  <link name="l1010"/>
  <link name="l1011"/>
  <link name="l1012"/>
  <link name="l1013"/>
  <link name="l1014"/>
  <link name="l1015"/>
  <link name="l1016"/>
  <link name="l1017"/>
  <link name="l1018"/>
  <link name="l1019"/>
  <link name="l1020"/>
  <link name="l1021"/>
  <link name="l1022"/>
  <link name="l1023"/>
  <link name="l1024"/>
  <link name="l1025"/>
  <link name="l1026"/>
  <link name="l1027"/>
  <link name="l1028"/>
  <link name="l1029"/>
  <link name="l1030"/>
  <link name="l1031"/>
  <link name="l1032"/>
  <link name="l1033"/>
  <link name="l1034"/>
  <link name="l1035"/>
  <link name="l1036"/>
  <link name="l1037"/>
  <link name="l1038"/>
  <link name="l1039"/>
  <link name="l1040"/>
  <link name="l1041"/>
  <link name="l1042"/>
  <link name="l1043"/>
  <link name="l1044"/>
  <link name="l1045"/>
  <link name="l1046"/>
  <link name="l1047"/>
  <link name="l1048"/>
  <link name="l1049"/>
  <link name="l1050"/>
  <link name="l1051"/>
  <link name="l1052"/>
  <link name="l1053"/>
  <link name="l1054"/>
  <link name="l1055"/>
  <link name="l1056"/>
  <link name="l1057"/>
  <link name="l1058"/>
  <link name="l1059"/>
  <link name="l1060"/>
  <link name="l1061"/>
  <link name="l1062"/>
  <link name="l1063"/>
  <link name="l1064"/>
  <link name="l1065"/>
  <link name="l1066"/>
  <link name="l1067"/>
  <link name="l1068"/>
  <link name="l1069"/>
  <link name="l1070"/>
  <link name="l1071"/>
  <link name="l1072"/>
  <link name="l1073"/>
  <link name="l1074"/>
  <link name="l1075"/>
  <link name="l1076"/>
  <link name="l1077"/>
  <link name="l1078"/>
  <link name="l1079"/>
  <link name="l1080"/>
  <link name="l1081"/>
  <link name="l1082"/>
  <link name="l1083"/>
  <link name="l1084"/>
  <link name="l1085"/>
  <link name="l1086"/>
  <link name="l1087"/>
  <link name="l1088"/>
  <link name="l1089"/>
  <link name="l1090"/>
  <link name="l1091"/>
  <link name="l1092"/>
  <link name="l1093"/>
  <link name="l1094"/>
  <link name="l1095"/>
  <link name="l1096"/>
  <link name="l1097"/>
  <link name="l1098"/>
  <link name="l1099"/>
  <joint name="j1" type="fixed"><parent link="l0"/><child link="l1"/></joint>
  <joint name="j2" type="fixed"><parent link="l1"/><child link="l2"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="l3"/></joint>
  <joint name="j4" type="fixed"><parent link="l3"/><child link="l4"/></joint>
  <joint name="j5" type="fixed"><parent link="l4"/><child link="l5"/></joint>
  <joint name="j6" type="fixed"><parent link="l5"/><child link="l6"/></joint>
  <joint name="j7" type="fixed"><parent link="l6"/><child link="l7"/></joint>
  <joint name="j8" type="fixed"><parent link="l7"/><child link="l8"/></joint>
  <joint name="j9" type="fixed"><parent link="l8"/><child link="l9"/></joint>
  <joint name="j10" type="fixed"><parent link="l9"/><child link="l10"/></joint>
  <joint name="j11" type="fixed"><parent link="l10"/><child link="l11"/></joint>
  <joint name="j12" type="fixed"><parent link="l11"/><child link="l12"/></joint>
  <joint name="j13" type="fixed"><parent link="l12"/><child link="l13"/></joint>
  <joint name="j14" type="fixed"><parent link="l13"/><child link="l14"/></joint>
  <joint name="j15" type="fixed"><parent link="l14"/><child link="l15"/></joint>
  <joint name="j16" type="fixed"><parent link="l15"/><child link="l16"/></joint>
  <joint name="j17" type="fixed"><parent link="l16"/><child link="l17"/></joint>
  <joint name="j18" type="fixed"><parent link="l17"/><child link="l18"/></joint>
  <joint name="j19" type="fixed"><parent link="l18"/><child link="l19"/></joint>
  <joint name="j20" type="fixed"><parent link="l19"/><child link="l20"/></joint>
  <joint name="j21" type="fixed"><parent link="l20"/><child link="l21"/></joint>
  <joint name="j22" type="fixed"><parent link="l21"/><child link="l22"/></joint>
  <joint name="j23" type="fixed"><parent link="l22"/><child link="l23"/></joint>
  <joint name="j24" type="fixed"><parent link="l23"/><child link="l24"/></joint>
  <joint name="j25" type="fixed"><parent link="l24"/><child link="l25"/></joint>
  <joint name="j26" type="fixed"><parent link="l25"/><child link="l26"/></joint>
  <joint name="j27" type="fixed"><parent link="l26"/><child link="l27"/></joint>
  <joint name="j28" type="fixed"><parent link="l27"/><child link="l28"/></joint>
  <joint name="j29" type="fixed"><parent link="l28"/><child link="l29"/></joint>
  <joint name="j30" type="fixed"><parent link="l29"/><child link="l30"/></joint>
  <joint name="j31" type="fixed"><parent link="l30"/><child link="l31"/></joint>
  <joint name="j32" type="fixed"><parent link="l31"/><child link="l32"/></joint>
  <joint name="j33" type="fixed"><parent link="l32"/><child link="l33"/></joint>
  <joint name="j34" type="fixed"><parent link="l33"/><child link="l34"/></joint>
  <joint name="j35" type="fixed"><parent link="l34"/><child link="l35"/></joint>
  <joint name="j36" type="fixed"><parent link="l35"/><child link="l36"/></joint>
  <joint name="j37" type="fixed"><parent link="l36"/><child link="l37"/></joint>
  <joint name="j38" type="fixed"><parent link="l37"/><child link="l38"/></joint>
  <joint name="j39" type="fixed"><parent link="l38"/><child link="l39"/></joint>
  <joint name="j40" type="fixed"><parent link="l39"/><child link="l40"/></joint>
  <joint name="j41" type="fixed"><parent link="l40"/><child link="l41"/></joint>
  <joint name="j42" type="fixed"><parent link="l41"/><child link="l42"/></joint>
  <joint name="j43" type="fixed"><parent link="l42"/><child link="l43"/></joint>
  <joint name="j44" type="fixed"><parent link="l43"/><child link="l44"/></joint>
  <joint name="j45" type="fixed"><parent link="l44"/><child link="l45"/></joint>
  <joint name="j46" type="fixed"><parent link="l45"/><child link="l46"/></joint>
  <joint name="j47" type="fixed"><parent link="l46"/><child link="l47"/></joint>
  <joint name="j48" type="fixed"><parent link="l47"/><child link="l48"/></joint>
  <joint name="j49" type="fixed"><parent link="l48"/><child link="l49"/></joint>
  <joint name="j50" type="fixed"><parent link="l49"/><child link="l50"/></joint>
  <joint name="j51" type="fixed"><parent link="l50"/><child link="l51"/></joint>
  <joint name="j52" type="fixed"><parent link="l51"/><child link="l52"/></joint>
  <joint name="j53" type="fixed"><parent link="l52"/><child link="l53"/></joint>
  <joint name="j54" type="fixed"><parent link="l53"/><child link="l54"/></joint>
  <joint name="j55" type="fixed"><parent link="l54"/><child link="l55"/></joint>
  <joint name="j56" type="fixed"><parent link="l55"/><child link="l56"/></joint>
  <joint name="j57" type="fixed"><parent link="l56"/><child link="l57"/></joint>
  <joint name="j58" type="fixed"><parent link="l57"/><child link="l58"/></joint>
  <joint name="j59" type="fixed"><parent link="l58"/><child link="l59"/></joint>
  <joint name="j60" type="fixed"><parent link="l59"/><child link="l60"/></joint>
  <joint name="j61" type="fixed"><parent link="l60"/><child link="l61"/></joint>
  <joint name="j62" type="fixed"><parent link="l61"/><child link="l62"/></joint>
  <joint name="j63" type="fixed"><parent link="l62"/><child link="l63"/></joint>
  <joint name="j64" type="fixed"><parent link="l63"/><child link="l64"/></joint>
  <joint name="j65" type="fixed"><parent link="l64"/><child link="l65"/></joint>
  <joint name="j66" type="fixed"><parent link="l65"/><child link="l66"/></joint>
  <joint name="j67" type="fixed"><parent link="l66"/><child link="l67"/></joint>
  <joint name="j68" type="fixed"><parent link="l67"/><child link="l68"/></joint>
  <joint name="j69" type="fixed"><parent link="l68"/><child link="l69"/></joint>
  <joint name="j70" type="fixed"><parent link="l69"/><child link="l70"/></joint>
  <joint name="j71" type="fixed"><parent link="l70"/><child link="l71"/></joint>
  <joint name="j72" type="fixed"><parent link="l71"/><child link="l72"/></joint>
  <joint name="j73" type="fixed"><parent link="l72"/><child link="l73"/></joint>
  <joint name="j74" type="fixed"><parent link="l73"/><child link="l74"/></joint>
  <joint name="j75" type="fixed"><parent link="l74"/><child link="l75"/></joint>
  <joint name="j76" type="fixed"><parent link="l75"/><child link="l76"/></joint>
  <joint name="j77" type="fixed"><parent link="l76"/><child link="l77"/></joint>
  <joint name="j78" type="fixed"><parent link="l77"/><child link="l78"/></joint>
  <joint name="j79" type="fixed"><parent link="l78"/><child link="l79"/></joint>
  <joint name="j80" type="fixed"><parent link="l79"/><child link="l80"/></joint>
  <joint name="j81" type="fixed"><parent link="l80"/><child link="l81"/></joint>
  <joint name="j82" type="fixed"><parent link="l81"/><child link="l82"/></joint>
  <joint name="j83" type="fixed"><parent link="l82"/><child link="l83"/></joint>
  <joint name="j84" type="fixed"><parent link="l83"/><child link="l84"/></joint>
  <joint name="j85" type="fixed"><parent link="l84"/><child link="l85"/></joint>
  <joint name="j86" type="fixed"><parent link="l85"/><child link="l86"/></joint>
  <joint name="j87" type="fixed"><parent link="l86"/><child link="l87"/></joint>
  <joint name="j88" type="fixed"><parent link="l87"/><child link="l88"/></joint>
  <joint name="j89" type="fixed"><parent link="l88"/><child link="l89"/></joint>
  <joint name="j90" type="fixed"><parent link="l89"/><child link="l90"/></joint>
  <joint name="j91" type="fixed"><parent link="l90"/><child link="l91"/></joint>
  <joint name="j92" type="fixed"><parent link="l91"/><child link="l92"/></joint>
  <joint name="j93" type="fixed"><parent link="l92"/><child link="l93"/></joint>
  <joint name="j94" type="fixed"><parent link="l93"/><child link="l94"/></joint>
  <joint name="j95" type="fixed"><parent link="l94"/><child link="l95"/></joint>
  <joint name="j96" type="fixed"><parent link="l95"/><child link="l96"/></joint>
  <joint name="j97" type="fixed"><parent link="l96"/><child link="l97"/></joint>
  <joint name="j98" type="fixed"><parent link="l97"/><child link="l98"/></joint>
  <joint name="j99" type="fixed"><parent link="l98"/><child link="l99"/></joint>
  <joint name="j100" type="fixed"><parent link="l99"/><child link="l100"/></joint>
  <joint name="j101" type="fixed"><parent link="l100"/><child link="l101"/></joint>
  <joint name="j102" type="fixed"><parent link="l101"/><child link="l102"/></joint>
  <joint name="j103" type="fixed"><parent link="l102"/><child link="l103"/></joint>
  <joint name="j104" type="fixed"><parent link="l103"/><child link="l104"/></joint>
  <joint name="j105" type="fixed"><parent link="l104"/><child link="l105"/></joint>
  <joint name="j106" type="fixed"><parent link="l105"/><child link="l106"/></joint>
  <joint name="j107" type="fixed"><parent link="l106"/><child link="l107"/></joint>
  <joint name="j108" type="fixed"><parent link="l107"/><child link="l108"/></joint>
  <joint name="j109" type="fixed"><parent link="l108"/><child link="l109"/></joint>
  <joint name="j110" type="fixed"><parent link="l109"/><child link="l110"/></joint>
  <joint name="j111" type="fixed"><parent link="l110"/><child link="l111"/></joint>
  <joint name="j112" type="fixed"><parent link="l111"/><child link="l112"/></joint>
  <joint name="j113" type="fixed"><parent link="l112"/><child link="l113"/></joint>
  <joint name="j114" type="fixed"><parent link="l113"/><child link="l114"/></joint>
  <joint name="j115" type="fixed"><parent link="l114"/><child link="l115"/></joint>
  <joint name="j116" type="fixed"><parent link="l115"/><child link="l116"/></joint>
  <joint name="j117" type="fixed"><parent link="l116"/><child link="l117"/></joint>
  <joint name="j118" type="fixed"><parent link="l117"/><child link="l118"/></joint>
  <joint name="j119" type="fixed"><parent link="l118"/><child link="l119"/></joint>
  <joint name="j120" type="fixed"><parent link="l119"/><child link="l120"/></joint>
  <joint name="j121" type="fixed"><parent link="l120"/><child link="l121"/></joint>
  <joint name="j122" type="fixed"><parent link="l121"/><child link="l122"/></joint>
  <joint name="j123" type="fixed"><parent link="l122"/><child link="l123"/></joint>
  <joint name="j124" type="fixed"><parent link="l123"/><child link="l124"/></joint>
  <joint name="j125" type="fixed"><parent link="l124"/><child link="l125"/></joint>
  <joint name="j126" type="fixed"><parent link="l125"/><child link="l126"/></joint>
  <joint name="j127" type="fixed"><parent link="l126"/><child link="l127"/></joint>
  <joint name="j128" type="fixed"><parent link="l127"/><child link="l128"/></joint>
  <joint name="j129" type="fixed"><parent link="l128"/><child link="l129"/></joint>
  <joint name="j130" type="fixed"><parent link="l129"/><child link="l130"/></joint>
  <joint name="j131" type="fixed"><parent link="l130"/><child link="l131"/></joint>
  <joint name="j132" type="fixed"><parent link="l131"/><child link="l132"/></joint>
  <joint name="j133" type="fixed"><parent link="l132"/><child link="l133"/></joint>
  <joint name="j134" type="fixed"><parent link="l133"/><child link="l134"/></joint>
  <joint name="j135" type="fixed"><parent link="l134"/><child link="l135"/></joint>
  <joint name="j136" type="fixed"><parent link="l135"/><child link="l136"/></joint>
  <joint name="j137" type="fixed"><parent link="l136"/><child link="l137"/></joint>
  <joint name="j138" type="fixed"><parent link="l137"/><child link="l138"/></joint>
  <joint name="j139" type="fixed"><parent link="l138"/><child link="l139"/></joint>
  <joint name="j140" type="fixed"><parent link="l139"/><child link="l140"/></joint>
  <joint name="j141" type="fixed"><parent link="l140"/><child link="l141"/></joint>
  <joint name="j142" type="fixed"><parent link="l141"/><child link="l142"/></joint>
  <joint name="j143" type="fixed"><parent link="l142"/><child link="l143"/></joint>
  <joint name="j144" type="fixed"><parent link="l143"/><child link="l144"/></joint>
  <joint name="j145" type="fixed"><parent link="l144"/><child link="l145"/></joint>
  <joint name="j146" type="fixed"><parent link="l145"/><child link="l146"/></joint>
  <joint name="j147" type="fixed"><parent link="l146"/><child link="l147"/></joint>
  <joint name="j148" type="fixed"><parent link="l147"/><child link="l148"/></joint>
  <joint name="j149" type="fixed"><parent link="l148"/><child link="l149"/></joint>
  <joint name="j150" type="fixed"><parent link="l149"/><child link="l150"/></joint>
  <joint name="j151" type="fixed"><parent link="l150"/><child link="l151"/></joint>
  <joint name="j152" type="fixed"><parent link="l151"/><child link="l152"/></joint>
  <joint name="j153" type="fixed"><parent link="l152"/><child link="l153"/></joint>
  <joint name="j154" type="fixed"><parent link="l153"/><child link="l154"/></joint>
  <joint name="j155" type="fixed"><parent link="l154"/><child link="l155"/></joint>
  <joint name="j156" type="fixed"><parent link="l155"/><child link="l156"/></joint>
  <joint name="j157" type="fixed"><parent link="l156"/><child link="l157"/></joint>
  <joint name="j158" type="fixed"><parent link="l157"/><child link="l158"/></joint>
  <joint name="j159" type="fixed"><parent link="l158"/><child link="l159"/></joint>
  <joint name="j160" type="fixed"><parent link="l159"/><child link="l160"/></joint>
  <joint name="j161" type="fixed"><parent link="l160"/><child link="l161"/></joint>
  <joint name="j162" type="fixed"><parent link="l161"/><child link="l162"/></joint>
  <joint name="j163" type="fixed"><parent link="l162"/><child link="l163"/></joint>
  <joint name="j164" type="fixed"><parent link="l163"/><child link="l164"/></joint>
  <joint name="j165" type="fixed"><parent link="l164"/><child link="l165"/></joint>
  <joint name="j166" type="fixed"><parent link="l165"/><child link="l166"/></joint>
  <joint name="j167" type="fixed"><parent link="l166"/><child link="l167"/></joint>
  <joint name="j168" type="fixed"><parent link="l167"/><child link="l168"/></joint>
  <joint name="j169" type="fixed"><parent link="l168"/><child link="l169"/></joint>
  <joint name="j170" type="fixed"><parent link="l169"/><child link="l170"/></joint>
  <joint name="j171" type="fixed"><parent link="l170"/><child link="l171"/></joint>
  <joint name="j172" type="fixed"><parent link="l171"/><child link="l172"/></joint>
  <joint name="j173" type="fixed"><parent link="l172"/><child link="l173"/></joint>
  <joint name="j174" type="fixed"><parent link="l173"/><child link="l174"/></joint>
  <joint name="j175" type="fixed"><parent link="l174"/><child link="l175"/></joint>
  <joint name="j176" type="fixed"><parent link="l175"/><child link="l176"/></joint>
  <joint name="j177" type="fixed"><parent link="l176"/><child link="l177"/></joint>
  <joint name="j178" type="fixed"><parent link="l177"/><child link="l178"/></joint>
  <joint name="j179" type="fixed"><parent link="l178"/><child link="l179"/></joint>
  <joint name="j180" type="fixed"><parent link="l179"/><child link="l180"/></joint>
  <joint name="j181" type="fixed"><parent link="l180"/><child link="l181"/></joint>
  <joint name="j182" type="fixed"><parent link="l181"/><child link="l182"/></joint>
  <joint name="j183" type="fixed"><parent link="l182"/><child link="l183"/></joint>
  <joint name="j184" type="fixed"><parent link="l183"/><child link="l184"/></joint>
  <joint name="j185" type="fixed"><parent link="l184"/><child link="l185"/></joint>
  <joint name="j186" type="fixed"><parent link="l185"/><child link="l186"/></joint>
  <joint name="j187" type="fixed"><parent link="l186"/><child link="l187"/></joint>
  <joint name="j188" type="fixed"><parent link="l187"/><child link="l188"/></joint>
  <joint name="j189" type="fixed"><parent link="l188"/><child link="l189"/></joint>
  <joint name="j190" type="fixed"><parent link="l189"/><child link="l190"/></joint>
  <joint name="j191" type="fixed"><parent link="l190"/><child link="l191"/></joint>
  <joint name="j192" type="fixed"><parent link="l191"/><child link="l192"/></joint>
  <joint name="j193" type="fixed"><parent link="l192"/><child link="l193"/></joint>
  <joint name="j194" type="fixed"><parent link="l193"/><child link="l194"/></joint>
  <joint name="j195" type="fixed"><parent link="l194"/><child link="l195"/></joint>
  <joint name="j196" type="fixed"><parent link="l195"/><child link="l196"/></joint>
  <joint name="j197" type="fixed"><parent link="l196"/><child link="l197"/></joint>
  <joint name="j198" type="fixed"><parent link="l197"/><child link="l198"/></joint>
  <joint name="j199" type="fixed"><parent link="l198"/><child link="l199"/></joint>
  <joint name="j200" type="fixed"><parent link="l199"/><child link="l200"/></joint>
  <joint name="j201" type="fixed"><parent link="l200"/><child link="l201"/></joint>
  <joint name="j202" type="fixed"><parent link="l201"/><child link="l202"/></joint>
  <joint name="j203" type="fixed"><parent link="l202"/><child link="l203"/></joint>
  <joint name="j204" type="fixed"><parent link="l203"/><child link="l204"/></joint>
  <joint name="j205" type="fixed"><parent link="l204"/><child link="l205"/></joint>
  <joint name="j206" type="fixed"><parent link="l205"/><child link="l206"/></joint>
  <joint name="j207" type="fixed"><parent link="l206"/><child link="l207"/></joint>
  <joint name="j208" type="fixed"><parent link="l207"/><child link="l208"/></joint>
  <joint name="j209" type="fixed"><parent link="l208"/><child link="l209"/></joint>
  <joint name="j210" type="fixed"><parent link="l209"/><child link="l210"/></joint>
  <joint name="j211" type="fixed"><parent link="l210"/><child link="l211"/></joint>
  <joint name="j212" type="fixed"><parent link="l211"/><child link="l212"/></joint>
  <joint name="j213" type="fixed"><parent link="l212"/><child link="l213"/></joint>
  <joint name="j214" type="fixed"><parent link="l213"/><child link="l214"/></joint>
  <joint name="j215" type="fixed"><parent link="l214"/><child link="l215"/></joint>
  <joint name="j216" type="fixed"><parent link="l215"/><child link="l216"/></joint>
  <joint name="j217" type="fixed"><parent link="l216"/><child link="l217"/></joint>
  <joint name="j218" type="fixed"><parent link="l217"/><child link="l218"/></joint>
  <joint name="j219" type="fixed"><parent link="l218"/><child link="l219"/></joint>
  <joint name="j220" type="fixed"><parent link="l219"/><child link="l220"/></joint>
  <joint name="j221" type="fixed"><parent link="l220"/><child link="l221"/></joint>
  <joint name="j222" type="fixed"><parent link="l221"/><child link="l222"/></joint>
  <joint name="j223" type="fixed"><parent link="l222"/><child link="l223"/></joint>
  <joint name="j224" type="fixed"><parent link="l223"/><child link="l224"/></joint>
  <joint name="j225" type="fixed"><parent link="l224"/><child link="l225"/></joint>
  <joint name="j226" type="fixed"><parent link="l225"/><child link="l226"/></joint>
  <joint name="j227" type="fixed"><parent link="l226"/><child link="l227"/></joint>
  <joint name="j228" type="fixed"><parent link="l227"/><child link="l228"/></joint>
  <joint name="j229" type="fixed"><parent link="l228"/><child link="l229"/></joint>
  <joint name="j230" type="fixed"><parent link="l229"/><child link="l230"/></joint>
  <joint name="j231" type="fixed"><parent link="l230"/><child link="l231"/></joint>
  <joint name="j232" type="fixed"><parent link="l231"/><child link="l232"/></joint>
  <joint name="j233" type="fixed"><parent link="l232"/><child link="l233"/></joint>
  <joint name="j234" type="fixed"><parent link="l233"/><child link="l234"/></joint>
  <joint name="j235" type="fixed"><parent link="l234"/><child link="l235"/></joint>
  <joint name="j236" type="fixed"><parent link="l235"/><child link="l236"/></joint>
  <joint name="j237" type="fixed"><parent link="l236"/><child link="l237"/></joint>
  <joint name="j238" type="fixed"><parent link="l237"/><child link="l238"/></joint>
  <joint name="j239" type="fixed"><parent link="l238"/><child link="l239"/></joint>
  <joint name="j240" type="fixed"><parent link="l239"/><child link="l240"/></joint>
  <joint name="j241" type="fixed"><parent link="l240"/><child link="l241"/></joint>
  <joint name="j242" type="fixed"><parent link="l241"/><child link="l242"/></joint>
  <joint name="j243" type="fixed"><parent link="l242"/><child link="l243"/></joint>
  <joint name="j244" type="fixed"><parent link="l243"/><child link="l244"/></joint>
  <joint name="j245" type="fixed"><parent link="l244"/><child link="l245"/></joint>
  <joint name="j246" type="fixed"><parent link="l245"/><child link="l246"/></joint>
  <joint name="j247" type="fixed"><parent link="l246"/><child link="l247"/></joint>
  <joint name="j248" type="fixed"><parent link="l247"/><child link="l248"/></joint>
  <joint name="j249" type="fixed"><parent link="l248"/><child link="l249"/></joint>
  <joint name="j250" type="fixed"><parent link="l249"/><child link="l250"/></joint>
  <joint name="j251" type="fixed"><parent link="l250"/><child link="l251"/></joint>
  <joint name="j252" type="fixed"><parent link="l251"/><child link="l252"/></joint>
  <joint name="j253" type="fixed"><parent link="l252"/><child link="l253"/></joint>
  <joint name="j254" type="fixed"><parent link="l253"/><child link="l254"/></joint>
  <joint name="j255" type="fixed"><parent link="l254"/><child link="l255"/></joint>
  <joint name="j256" type="fixed"><parent link="l255"/><child link="l256"/></joint>
  <joint name="j257" type="fixed"><parent link="l256"/><child link="l257"/></joint>
  <joint name="j258" type="fixed"><parent link="l257"/><child link="l258"/></joint>
  <joint name="j259" type="fixed"><parent link="l258"/><child link="l259"/></joint>
  <joint name="j260" type="fixed"><parent link="l259"/><child link="l260"/></joint>
  <joint name="j261" type="fixed"><parent link="l260"/><child link="l261"/></joint>
  <joint name="j262" type="fixed"><parent link="l261"/><child link="l262"/></joint>
  <joint name="j263" type="fixed"><parent link="l262"/><child link="l263"/></joint>
  <joint name="j264" type="fixed"><parent link="l263"/><child link="l264"/></joint>
  <joint name="j265" type="fixed"><parent link="l264"/><child link="l265"/></joint>
  <joint name="j266" type="fixed"><parent link="l265"/><child link="l266"/></joint>
  <joint name="j267" type="fixed"><parent link="l266"/><child link="l267"/></joint>
  <joint name="j268" type="fixed"><parent link="l267"/><child link="l268"/></joint>
  <joint name="j269" type="fixed"><parent link="l268"/><child link="l269"/></joint>
  <joint name="j270" type="fixed"><parent link="l269"/><child link="l270"/></joint>
  <joint name="j271" type="fixed"><parent link="l270"/><child link="l271"/></joint>
  <joint name="j272" type="fixed"><parent link="l271"/><child link="l272"/></joint>
  <joint name="j273" type="fixed"><parent link="l272"/><child link="l273"/></joint>
  <joint name="j274" type="fixed"><parent link="l273"/><child link="l274"/></joint>
  <joint name="j275" type="fixed"><parent link="l274"/><child link="l275"/></joint>
  <joint name="j276" type="fixed"><parent link="l275"/><child link="l276"/></joint>
  <joint name="j277" type="fixed"><parent link="l276"/><child link="l277"/></joint>
  <joint name="j278" type="fixed"><parent link="l277"/><child link="l278"/></joint>
  <joint name="j279" type="fixed"><parent link="l278"/><child link="l279"/></joint>
  <joint name="j280" type="fixed"><parent link="l279"/><child link="l280"/></joint>
  <joint name="j281" type="fixed"><parent link="l280"/><child link="l281"/></joint>
  <joint name="j282" type="fixed"><parent link="l281"/><child link="l282"/></joint>
  <joint name="j283" type="fixed"><parent link="l282"/><child link="l283"/></joint>
  <joint name="j284" type="fixed"><parent link="l283"/><child link="l284"/></joint>
  <joint name="j285" type="fixed"><parent link="l284"/><child link="l285"/></joint>
  <joint name="j286" type="fixed"><parent link="l285"/><child link="l286"/></joint>
  <joint name="j287" type="fixed"><parent link="l286"/><child link="l287"/></joint>
  <joint name="j288" type="fixed"><parent link="l287"/><child link="l288"/></joint>
  <joint name="j289" type="fixed"><parent link="l288"/><child link="l289"/></joint>
  <joint name="j290" type="fixed"><parent link="l289"/><child link="l290"/></joint>
  <joint name="j291" type="fixed"><parent link="l290"/><child link="l291"/></joint>
  <joint name="j292" type="fixed"><parent link="l291"/><child link="l292"/></joint>
  <joint name="j293" type="fixed"><parent link="l292"/><child link="l293"/></joint>
  <joint name="j294" type="fixed"><parent link="l293"/><child link="l294"/></joint>
  <joint name="j295" type="fixed"><parent link="l294"/><child link="l295"/></joint>
  <joint name="j296" type="fixed"><parent link="l295"/><child link="l296"/></joint>
  <joint name="j297" type="fixed"><parent link="l296"/><child link="l297"/></joint>
  <joint name="j298" type="fixed"><parent link="l297"/><child link="l298"/></joint>
  <joint name="j299" type="fixed"><parent link="l298"/><child link="l299"/></joint>
  <joint name="j300" type="fixed"><parent link="l299"/><child link="l300"/></joint>
  <joint name="j301" type="fixed"><parent link="l300"/><child link="l301"/></joint>
  <joint name="j302" type="fixed"><parent link="l301"/><child link="l302"/></joint>
  <joint name="j303" type="fixed"><parent link="l302"/><child link="l303"/></joint>
  <joint name="j304" type="fixed"><parent link="l303"/><child link="l304"/></joint>
  <joint name="j305" type="fixed"><parent link="l304"/><child link="l305"/></joint>
  <joint name="j306" type="fixed"><parent link="l305"/><child link="l306"/></joint>
  <joint name="j307" type="fixed"><parent link="l306"/><child link="l307"/></joint>
  <joint name="j308" type="fixed"><parent link="l307"/><child link="l308"/></joint>
  <joint name="j309" type="fixed"><parent link="l308"/><child link="l309"/></joint>
  <joint name="j310" type="fixed"><parent link="l309"/><child link="l310"/></joint>
  <joint name="j311" type="fixed"><parent link="l310"/><child link="l311"/></joint>
  <joint name="j312" type="fixed"><parent link="l311"/><child link="l312"/></joint>
  <joint name="j313" type="fixed"><parent link="l312"/><child link="l313"/></joint>
  <joint name="j314" type="fixed"><parent link="l313"/><child link="l314"/></joint>
  <joint name="j315" type="fixed"><parent link="l314"/><child link="l315"/></joint>
  <joint name="j316" type="fixed"><parent link="l315"/><child link="l316"/></joint>
  <joint name="j317" type="fixed"><parent link="l316"/><child link="l317"/></joint>
  <joint name="j318" type="fixed"><parent link="l317"/><child link="l318"/></joint>
  <joint name="j319" type="fixed"><parent link="l318"/><child link="l319"/></joint>
  <joint name="j320" type="fixed"><parent link="l319"/><child link="l320"/></joint>
  <joint name="j321" type="fixed"><parent link="l320"/><child link="l321"/></joint>
  <joint name="j322" type="fixed"><parent link="l321"/><child link="l322"/></joint>
  <joint name="j323" type="fixed"><parent link="l322"/><child link="l323"/></joint>
  <joint name="j324" type="fixed"><parent link="l323"/><child link="l324"/></joint>
  <joint name="j325" type="fixed"><parent link="l324"/><child link="l325"/></joint>
  <joint name="j326" type="fixed"><parent link="l325"/><child link="l326"/></joint>
  <joint name="j327" type="fixed"><parent link="l326"/><child link="l327"/></joint>
  <joint name="j328" type="fixed"><parent link="l327"/><child link="l328"/></joint>
  <joint name="j329" type="fixed"><parent link="l328"/><child link="l329"/></joint>
  <joint name="j330" type="fixed"><parent link="l329"/><child link="l330"/></joint>
  <joint name="j331" type="fixed"><parent link="l330"/><child link="l331"/></joint>
  <joint name="j332" type="fixed"><parent link="l331"/><child link="l332"/></joint>
  <joint name="j333" type="fixed"><parent link="l332"/><child link="l333"/></joint>
  <joint name="j334" type="fixed"><parent link="l333"/><child link="l334"/></joint>
  <joint name="j335" type="fixed"><parent link="l334"/><child link="l335"/></joint>
  <joint name="j336" type="fixed"><parent link="l335"/><child link="l336"/></joint>
  <joint name="j337" type="fixed"><parent link="l336"/><child link="l337"/></joint>
  <joint name="j338" type="fixed"><parent link="l337"/><child link="l338"/></joint>
  <joint name="j339" type="fixed"><parent link="l338"/><child link="l339"/></joint>
  <joint name="j340" type="fixed"><parent link="l339"/><child link="l340"/></joint>
  <joint name="j341" type="fixed"><parent link="l340"/><child link="l341"/></joint>
  <joint name="j342" type="fixed"><parent link="l341"/><child link="l342"/></joint>
  <joint name="j343" type="fixed"><parent link="l342"/><child link="l343"/></joint>
  <joint name="j344" type="fixed"><parent link="l343"/><child link="l344"/></joint>
  <joint name="j345" type="fixed"><parent link="l344"/><child link="l345"/></joint>
  <joint name="j346" type="fixed"><parent link="l345"/><child link="l346"/></joint>
  <joint name="j347" type="fixed"><parent link="l346"/><child link="l347"/></joint>
  <joint name="j348" type="fixed"><parent link="l347"/><child link="l348"/></joint>
  <joint name="j349" type="fixed"><parent link="l348"/><child link="l349"/></joint>
  <joint name="j350" type="fixed"><parent link="l349"/><child link="l350"/></joint>
  <joint name="j351" type="fixed"><parent link="l350"/><child link="l351"/></joint>
  <joint name="j352" type="fixed"><parent link="l351"/><child link="l352"/></joint>
  <joint name="j353" type="fixed"><parent link="l352"/><child link="l353"/></joint>
  <joint name="j354" type="fixed"><parent link="l353"/><child link="l354"/></joint>
  <joint name="j355" type="fixed"><parent link="l354"/><child link="l355"/></joint>
  <joint name="j356" type="fixed"><parent link="l355"/><child link="l356"/></joint>
  <joint name="j357" type="fixed"><parent link="l356"/><child link="l357"/></joint>
  <joint name="j358" type="fixed"><parent link="l357"/><child link="l358"/></joint>
  <joint name="j359" type="fixed"><parent link="l358"/><child link="l359"/></joint>
  <joint name="j360" type="fixed"><parent link="l359"/><child link="l360"/></joint>
  <joint name="j361" type="fixed"><parent link="l360"/><child link="l361"/></joint>
  <joint name="j362" type="fixed"><parent link="l361"/><child link="l362"/></joint>
  <joint name="j363" type="fixed"><parent link="l362"/><child link="l363"/></joint>
  <joint name="j364" type="fixed"><parent link="l363"/><child link="l364"/></joint>
  <joint name="j365" type="fixed"><parent link="l364"/><child link="l365"/></joint>
  <joint name="j366" type="fixed"><parent link="l365"/><child link="l366"/></joint>
  <joint name="j367" type="fixed"><parent link="l366"/><child link="l367"/></joint>
  <joint name="j368" type="fixed"><parent link="l367"/><child link="l368"/></joint>
  <joint name="j369" type="fixed"><parent link="l368"/><child link="l369"/></joint>
  <joint name="j370" type="fixed"><parent link="l369"/><child link="l370"/></joint>
  <joint name="j371" type="fixed"><parent link="l370"/><child link="l371"/></joint>
  <joint name="j372" type="fixed"><parent link="l371"/><child link="l372"/></joint>
  <joint name="j373" type="fixed"><parent link="l372"/><child link="l373"/></joint>
  <joint name="j374" type="fixed"><parent link="l373"/><child link="l374"/></joint>
  <joint name="j375" type="fixed"><parent link="l374"/><child link="l375"/></joint>
  <joint name="j376" type="fixed"><parent link="l375"/><child link="l376"/></joint>
  <joint name="j377" type="fixed"><parent link="l376"/><child link="l377"/></joint>
  <joint name="j378" type="fixed"><parent link="l377"/><child link="l378"/></joint>
  <joint name="j379" type="fixed"><parent link="l378"/><child link="l379"/></joint>
  <joint name="j380" type="fixed"><parent link="l379"/><child link="l380"/></joint>
  <joint name="j381" type="fixed"><parent link="l380"/><child link="l381"/></joint>
  <joint name="j382" type="fixed"><parent link="l381"/><child link="l382"/></joint>
  <joint name="j383" type="fixed"><parent link="l382"/><child link="l383"/></joint>
  <joint name="j384" type="fixed"><parent link="l383"/><child link="l384"/></joint>
  <joint name="j385" type="fixed"><parent link="l384"/><child link="l385"/></joint>
  <joint name="j386" type="fixed"><parent link="l385"/><child link="l386"/></joint>
  <joint name="j387" type="fixed"><parent link="l386"/><child link="l387"/></joint>
  <joint name="j388" type="fixed"><parent link="l387"/><child link="l388"/></joint>
  <joint name="j389" type="fixed"><parent link="l388"/><child link="l389"/></joint>
  <joint name="j390" type="fixed"><parent link="l389"/><child link="l390"/></joint>
  <joint name="j391" type="fixed"><parent link="l390"/><child link="l391"/></joint>
  <joint name="j392" type="fixed"><parent link="l391"/><child link="l392"/></joint>
  <joint name="j393" type="fixed"><parent link="l392"/><child link="l393"/></joint>
  <joint name="j394" type="fixed"><parent link="l393"/><child link="l394"/></joint>
  <joint name="j395" type="fixed"><parent link="l394"/><child link="l395"/></joint>
  <joint name="j396" type="fixed"><parent link="l395"/><child link="l396"/></joint>
  <joint name="j397" type="fixed"><parent link="l396"/><child link="l397"/></joint>
  <joint name="j398" type="fixed"><parent link="l397"/><child link="l398"/></joint>
  <joint name="j399" type="fixed"><parent link="l398"/><child link="l399"/></joint>
  <joint name="j400" type="fixed"><parent link="l399"/><child link="l400"/></joint>
  <joint name="j401" type="fixed"><parent link="l400"/><child link="l401"/></joint>
  <joint name="j402" type="fixed"><parent link="l401"/><child link="l402"/></joint>
  <joint name="j403" type="fixed"><parent link="l402"/><child link="l403"/></joint>
  <joint name="j404" type="fixed"><parent link="l403"/><child link="l404"/></joint>
  <joint name="j405" type="fixed"><parent link="l404"/><child link="l405"/></joint>
  <joint name="j406" type="fixed"><parent link="l405"/><child link="l406"/></joint>
  <joint name="j407" type="fixed"><parent link="l406"/><child link="l407"/></joint>
  <joint name="j408" type="fixed"><parent link="l407"/><child link="l408"/></joint>
  <joint name="j409" type="fixed"><parent link="l408"/><child link="l409"/></joint>
  <joint name="j410" type="fixed"><parent link="l409"/><child link="l410"/></joint>
  <joint name="j411" type="fixed"><parent link="l410"/><child link="l411"/></joint>
  <joint name="j412" type="fixed"><parent link="l411"/><child link="l412"/></joint>
  <joint name="j413" type="fixed"><parent link="l412"/><child link="l413"/></joint>
  <joint name="j414" type="fixed"><parent link="l413"/><child link="l414"/></joint>
  <joint name="j415" type="fixed"><parent link="l414"/><child link="l415"/></joint>
  <joint name="j416" type="fixed"><parent link="l415"/><child link="l416"/></joint>
  <joint name="j417" type="fixed"><parent link="l416"/><child link="l417"/></joint>
  <joint name="j418" type="fixed"><parent link="l417"/><child link="l418"/></joint>
  <joint name="j419" type="fixed"><parent link="l418"/><child link="l419"/></joint>
  <joint name="j420" type="fixed"><parent link="l419"/><child link="l420"/></joint>
  <joint name="j421" type="fixed"><parent link="l420"/><child link="l421"/></joint>
  <joint name="j422" type="fixed"><parent link="l421"/><child link="l422"/></joint>
  <joint name="j423" type="fixed"><parent link="l422"/><child link="l423"/></joint>
  <joint name="j424" type="fixed"><parent link="l423"/><child link="l424"/></joint>
  <joint name="j425" type="fixed"><parent link="l424"/><child link="l425"/></joint>
  <joint name="j426" type="fixed"><parent link="l425"/><child link="l426"/></joint>
  <joint name="j427" type="fixed"><parent link="l426"/><child link="l427"/></joint>
  <joint name="j428" type="fixed"><parent link="l427"/><child link="l428"/></joint>
  <joint name="j429" type="fixed"><parent link="l428"/><child link="l429"/></joint>
  <joint name="j430" type="fixed"><parent link="l429"/><child link="l430"/></joint>
  <joint name="j431" type="fixed"><parent link="l430"/><child link="l431"/></joint>
  <joint name="j432" type="fixed"><parent link="l431"/><child link="l432"/></joint>
  <joint name="j433" type="fixed"><parent link="l432"/><child link="l433"/></joint>
  <joint name="j434" type="fixed"><parent link="l433"/><child link="l434"/></joint>
  <joint name="j435" type="fixed"><parent link="l434"/><child link="l435"/></joint>
  <joint name="j436" type="fixed"><parent link="l435"/><child link="l436"/></joint>
  <joint name="j437" type="fixed"><parent link="l436"/><child link="l437"/></joint>
  <joint name="j438" type="fixed"><parent link="l437"/><child link="l438"/></joint>
  <joint name="j439" type="fixed"><parent link="l438"/><child link="l439"/></joint>
  <joint name="j440" type="fixed"><parent link="l439"/><child link="l440"/></joint>
  <joint name="j441" type="fixed"><parent link="l440"/><child link="l441"/></joint>
  <joint name="j442" type="fixed"><parent link="l441"/><child link="l442"/></joint>
  <joint name="j443" type="fixed"><parent link="l442"/><child link="l443"/></joint>
  <joint name="j444" type="fixed"><parent link="l443"/><child link="l444"/></joint>
  <joint name="j445" type="fixed"><parent link="l444"/><child link="l445"/></joint>
  <joint name="j446" type="fixed"><parent link="l445"/><child link="l446"/></joint>
  <joint name="j447" type="fixed"><parent link="l446"/><child link="l447"/></joint>
  <joint name="j448" type="fixed"><parent link="l447"/><child link="l448"/></joint>
  <joint name="j449" type="fixed"><parent link="l448"/><child link="l449"/></joint>
  <joint name="j450" type="fixed"><parent link="l449"/><child link="l450"/></joint>
  <joint name="j451" type="fixed"><parent link="l450"/><child link="l451"/></joint>
  <joint name="j452" type="fixed"><parent link="l451"/><child link="l452"/></joint>
  <joint name="j453" type="fixed"><parent link="l452"/><child link="l453"/></joint>
  <joint name="j454" type="fixed"><parent link="l453"/><child link="l454"/></joint>
  <joint name="j455" type="fixed"><parent link="l454"/><child link="l455"/></joint>
  <joint name="j456" type="fixed"><parent link="l455"/><child link="l456"/></joint>
  <joint name="j457" type="fixed"><parent link="l456"/><child link="l457"/></joint>
  <joint name="j458" type="fixed"><parent link="l457"/><child link="l458"/></joint>
  <joint name="j459" type="fixed"><parent link="l458"/><child link="l459"/></joint>
  <joint name="j460" type="fixed"><parent link="l459"/><child link="l460"/></joint>
  <joint name="j461" type="fixed"><parent link="l460"/><child link="l461"/></joint>
  <joint name="j462" type="fixed"><parent link="l461"/><child link="l462"/></joint>
  <joint name="j463" type="fixed"><parent link="l462"/><child link="l463"/></joint>
  <joint name="j464" type="fixed"><parent link="l463"/><child link="l464"/></joint>
  <joint name="j465" type="fixed"><parent link="l464"/><child link="l465"/></joint>
  <joint name="j466" type="fixed"><parent link="l465"/><child link="l466"/></joint>
  <joint name="j467" type="fixed"><parent link="l466"/><child link="l467"/></joint>
  <joint name="j468" type="fixed"><parent link="l467"/><child link="l468"/></joint>
  <joint name="j469" type="fixed"><parent link="l468"/><child link="l469"/></joint>
  <joint name="j470" type="fixed"><parent link="l469"/><child link="l470"/></joint>
  <joint name="j471" type="fixed"><parent link="l470"/><child link="l471"/></joint>
  <joint name="j472" type="fixed"><parent link="l471"/><child link="l472"/></joint>
  <joint name="j473" type="fixed"><parent link="l472"/><child link="l473"/></joint>
  <joint name="j474" type="fixed"><parent link="l473"/><child link="l474"/></joint>
  <joint name="j475" type="fixed"><parent link="l474"/><child link="l475"/></joint>
  <joint name="j476" type="fixed"><parent link="l475"/><child link="l476"/></joint>
  <joint name="j477" type="fixed"><parent link="l476"/><child link="l477"/></joint>
  <joint name="j478" type="fixed"><parent link="l477"/><child link="l478"/></joint>
  <joint name="j479" type="fixed"><parent link="l478"/><child link="l479"/></joint>
  <joint name="j480" type="fixed"><parent link="l479"/><child link="l480"/></joint>
  <joint name="j481" type="fixed"><parent link="l480"/><child link="l481"/></joint>
  <joint name="j482" type="fixed"><parent link="l481"/><child link="l482"/></joint>
  <joint name="j483" type="fixed"><parent link="l482"/><child link="l483"/></joint>
  <joint name="j484" type="fixed"><parent link="l483"/><child link="l484"/></joint>
  <joint name="j485" type="fixed"><parent link="l484"/><child link="l485"/></joint>
  <joint name="j486" type="fixed"><parent link="l485"/><child link="l486"/></joint>
  <joint name="j487" type="fixed"><parent link="l486"/><child link="l487"/></joint>
  <joint name="j488" type="fixed"><parent link="l487"/><child link="l488"/></joint>
  <joint name="j489" type="fixed"><parent link="l488"/><child link="l489"/></joint>
  <joint name="j490" type="fixed"><parent link="l489"/><child link="l490"/></joint>
  <joint name="j491" type="fixed"><parent link="l490"/><child link="l491"/></joint>
  <joint name="j492" type="fixed"><parent link="l491"/><child link="l492"/></joint>
  <joint name="j493" type="fixed"><parent link="l492"/><child link="l493"/></joint>
  <joint name="j494" type="fixed"><parent link="l493"/><child link="l494"/></joint>
  <joint name="j495" type="fixed"><parent link="l494"/><child link="l495"/></joint>
  <joint name="j496" type="fixed"><parent link="l495"/><child link="l496"/></joint>
  <joint name="j497" type="fixed"><parent link="l496"/><child link="l497"/></joint>
  <joint name="j498" type="fixed"><parent link="l497"/><child link="l498"/></joint>
  <joint name="j499" type="fixed"><parent link="l498"/><child link="l499"/></joint>
  <joint name="j500" type="fixed"><parent link="l499"/><child link="l500"/></joint>
  <joint name="j501" type="fixed"><parent link="l500"/><child link="l501"/></joint>
  <joint name="j502" type="fixed"><parent link="l501"/><child link="l502"/></joint>
  <joint name="j503" type="fixed"><parent link="l502"/><child link="l503"/></joint>
  <joint name="j504" type="fixed"><parent link="l503"/><child link="l504"/></joint>
  <joint name="j505" type="fixed"><parent link="l504"/><child link="l505"/></joint>
  <joint name="j506" type="fixed"><parent link="l505"/><child link="l506"/></joint>
  <joint name="j507" type="fixed"><parent link="l506"/><child link="l507"/></joint>
  <joint name="j508" type="fixed"><parent link="l507"/><child link="l508"/></joint>
  <joint name="j509" type="fixed"><parent link="l508"/><child link="l509"/></joint>
  <joint name="j510" type="fixed"><parent link="l509"/><child link="l510"/></joint>
  <joint name="j511" type="fixed"><parent link="l510"/><child link="l511"/></joint>
  <joint name="j512" type="fixed"><parent link="l511"/><child link="l512"/></joint>
  <joint name="j513" type="fixed"><parent link="l512"/><child link="l513"/></joint>
  <joint name="j514" type="fixed"><parent link="l513"/><child link="l514"/></joint>
  <joint name="j515" type="fixed"><parent link="l514"/><child link="l515"/></joint>
  <joint name="j516" type="fixed"><parent link="l515"/><child link="l516"/></joint>
  <joint name="j517" type="fixed"><parent link="l516"/><child link="l517"/></joint>
  <joint name="j518" type="fixed"><parent link="l517"/><child link="l518"/></joint>
  <joint name="j519" type="fixed"><parent link="l518"/><child link="l519"/></joint>
  <joint name="j520" type="fixed"><parent link="l519"/><child link="l520"/></joint>
  <joint name="j521" type="fixed"><parent link="l520"/><child link="l521"/></joint>
  <joint name="j522" type="fixed"><parent link="l521"/><child link="l522"/></joint>
  <joint name="j523" type="fixed"><parent link="l522"/><child link="l523"/></joint>
  <joint name="j524" type="fixed"><parent link="l523"/><child link="l524"/></joint>
  <joint name="j525" type="fixed"><parent link="l524"/><child link="l525"/></joint>
  <joint name="j526" type="fixed"><parent link="l525"/><child link="l526"/></joint>
  <joint name="j527" type="fixed"><parent link="l526"/><child link="l527"/></joint>
  <joint name="j528" type="fixed"><parent link="l527"/><child link="l528"/></joint>
  <joint name="j529" type="fixed"><parent link="l528"/><child link="l529"/></joint>
  <joint name="j530" type="fixed"><parent link="l529"/><child link="l530"/></joint>
  <joint name="j531" type="fixed"><parent link="l530"/><child link="l531"/></joint>
  <joint name="j532" type="fixed"><parent link="l531"/><child link="l532"/></joint>
  <joint name="j533" type="fixed"><parent link="l532"/><child link="l533"/></joint>
  <joint name="j534" type="fixed"><parent link="l533"/><child link="l534"/></joint>
  <joint name="j535" type="fixed"><parent link="l534"/><child link="l535"/></joint>
  <joint name="j536" type="fixed"><parent link="l535"/><child link="l536"/></joint>
  <joint name="j537" type="fixed"><parent link="l536"/><child link="l537"/></joint>
  <joint name="j538" type="fixed"><parent link="l537"/><child link="l538"/></joint>
  <joint name="j539" type="fixed"><parent link="l538"/><child link="l539"/></joint>
  <joint name="j540" type="fixed"><parent link="l539"/><child link="l540"/></joint>
  <joint name="j541" type="fixed"><parent link="l540"/><child link="l541"/></joint>
  <joint name="j542" type="fixed"><parent link="l541"/><child link="l542"/></joint>
  <joint name="j543" type="fixed"><parent link="l542"/><child link="l543"/></joint>
  <joint name="j544" type="fixed"><parent link="l543"/><child link="l544"/></joint>
  <joint name="j545" type="fixed"><parent link="l544"/><child link="l545"/></joint>
  <joint name="j546" type="fixed"><parent link="l545"/><child link="l546"/></joint>
  <joint name="j547" type="fixed"><parent link="l546"/><child link="l547"/></joint>
  <joint name="j548" type="fixed"><parent link="l547"/><child link="l548"/></joint>
  <joint name="j549" type="fixed"><parent link="l548"/><child link="l549"/></joint>
  <joint name="j550" type="fixed"><parent link="l549"/><child link="l550"/></joint>
  <joint name="j551" type="fixed"><parent link="l550"/><child link="l551"/></joint>
  <joint name="j552" type="fixed"><parent link="l551"/><child link="l552"/></joint>
  <joint name="j553" type="fixed"><parent link="l552"/><child link="l553"/></joint>
  <joint name="j554" type="fixed"><parent link="l553"/><child link="l554"/></joint>
  <joint name="j555" type="fixed"><parent link="l554"/><child link="l555"/></joint>
  <joint name="j556" type="fixed"><parent link="l555"/><child link="l556"/></joint>
  <joint name="j557" type="fixed"><parent link="l556"/><child link="l557"/></joint>
  <joint name="j558" type="fixed"><parent link="l557"/><child link="l558"/></joint>
  <joint name="j559" type="fixed"><parent link="l558"/><child link="l559"/></joint>
  <joint name="j560" type="fixed"><parent link="l559"/><child link="l560"/></joint>
  <joint name="j561" type="fixed"><parent link="l560"/><child link="l561"/></joint>
  <joint name="j562" type="fixed"><parent link="l561"/><child link="l562"/></joint>
  <joint name="j563" type="fixed"><parent link="l562"/><child link="l563"/></joint>
  <joint name="j564" type="fixed"><parent link="l563"/><child link="l564"/></joint>
  <joint name="j565" type="fixed"><parent link="l564"/><child link="l565"/></joint>
  <joint name="j566" type="fixed"><parent link="l565"/><child link="l566"/></joint>
  <joint name="j567" type="fixed"><parent link="l566"/><child link="l567"/></joint>
  <joint name="j568" type="fixed"><parent link="l567"/><child link="l568"/></joint>
  <joint name="j569" type="fixed"><parent link="l568"/><child link="l569"/></joint>
  <joint name="j570" type="fixed"><parent link="l569"/><child link="l570"/></joint>
  <joint name="j571" type="fixed"><parent link="l570"/><child link="l571"/></joint>
  <joint name="j572" type="fixed"><parent link="l571"/><child link="l572"/></joint>
  <joint name="j573" type="fixed"><parent link="l572"/><child link="l573"/></joint>
  <joint name="j574" type="fixed"><parent link="l573"/><child link="l574"/></joint>
  <joint name="j575" type="fixed"><parent link="l574"/><child link="l575"/></joint>
  <joint name="j576" type="fixed"><parent link="l575"/><child link="l576"/></joint>
  <joint name="j577" type="fixed"><parent link="l576"/><child link="l577"/></joint>
  <joint name="j578" type="fixed"><parent link="l577"/><child link="l578"/></joint>
  <joint name="j579" type="fixed"><parent link="l578"/><child link="l579"/></joint>
  <joint name="j580" type="fixed"><parent link="l579"/><child link="l580"/></joint>
  <joint name="j581" type="fixed"><parent link="l580"/><child link="l581"/></joint>
  <joint name="j582" type="fixed"><parent link="l581"/><child link="l582"/></joint>
  <joint name="j583" type="fixed"><parent link="l582"/><child link="l583"/></joint>
  <joint name="j584" type="fixed"><parent link="l583"/><child link="l584"/></joint>
  <joint name="j585" type="fixed"><parent link="l584"/><child link="l585"/></joint>
  <joint name="j586" type="fixed"><parent link="l585"/><child link="l586"/></joint>
  <joint name="j587" type="fixed"><parent link="l586"/><child link="l587"/></joint>
  <joint name="j588" type="fixed"><parent link="l587"/><child link="l588"/></joint>
  <joint name="j589" type="fixed"><parent link="l588"/><child link="l589"/></joint>
  <joint name="j590" type="fixed"><parent link="l589"/><child link="l590"/></joint>
  <joint name="j591" type="fixed"><parent link="l590"/><child link="l591"/></joint>
  <joint name="j592" type="fixed"><parent link="l591"/><child link="l592"/></joint>
  <joint name="j593" type="fixed"><parent link="l592"/><child link="l593"/></joint>
  <joint name="j594" type="fixed"><parent link="l593"/><child link="l594"/></joint>
  <joint name="j595" type="fixed"><parent link="l594"/><child link="l595"/></joint>
  <joint name="j596" type="fixed"><parent link="l595"/><child link="l596"/></joint>
  <joint name="j597" type="fixed"><parent link="l596"/><child link="l597"/></joint>
  <joint name="j598" type="fixed"><parent link="l597"/><child link="l598"/></joint>
  <joint name="j599" type="fixed"><parent link="l598"/><child link="l599"/></joint>
  <joint name="j600" type="fixed"><parent link="l599"/><child link="l600"/></joint>
  <joint name="j601" type="fixed"><parent link="l600"/><child link="l601"/></joint>
  <joint name="j602" type="fixed"><parent link="l601"/><child link="l602"/></joint>
  <joint name="j603" type="fixed"><parent link="l602"/><child link="l603"/></joint>
  <joint name="j604" type="fixed"><parent link="l603"/><child link="l604"/></joint>
  <joint name="j605" type="fixed"><parent link="l604"/><child link="l605"/></joint>
  <joint name="j606" type="fixed"><parent link="l605"/><child link="l606"/></joint>
  <joint name="j607" type="fixed"><parent link="l606"/><child link="l607"/></joint>
  <joint name="j608" type="fixed"><parent link="l607"/><child link="l608"/></joint>
  <joint name="j609" type="fixed"><parent link="l608"/><child link="l609"/></joint>
  <joint name="j610" type="fixed"><parent link="l609"/><child link="l610"/></joint>
  <joint name="j611" type="fixed"><parent link="l610"/><child link="l611"/></joint>
  <joint name="j612" type="fixed"><parent link="l611"/><child link="l612"/></joint>
  <joint name="j613" type="fixed"><parent link="l612"/><child link="l613"/></joint>
  <joint name="j614" type="fixed"><parent link="l613"/><child link="l614"/></joint>
  <joint name="j615" type="fixed"><parent link="l614"/><child link="l615"/></joint>
  <joint name="j616" type="fixed"><parent link="l615"/><child link="l616"/></joint>
  <joint name="j617" type="fixed"><parent link="l616"/><child link="l617"/></joint>
  <joint name="j618" type="fixed"><parent link="l617"/><child link="l618"/></joint>
  <joint name="j619" type="fixed"><parent link="l618"/><child link="l619"/></joint>
  <joint name="j620" type="fixed"><parent link="l619"/><child link="l620"/></joint>
  <joint name="j621" type="fixed"><parent link="l620"/><child link="l621"/></joint>
  <joint name="j622" type="fixed"><parent link="l621"/><child link="l622"/></joint>
  <joint name="j623" type="fixed"><parent link="l622"/><child link="l623"/></joint>
  <joint name="j624" type="fixed"><parent link="l623"/><child link="l624"/></joint>
  <joint name="j625" type="fixed"><parent link="l624"/><child link="l625"/></joint>
  <joint name="j626" type="fixed"><parent link="l625"/><child link="l626"/></joint>
  <joint name="j627" type="fixed"><parent link="l626"/><child link="l627"/></joint>
  <joint name="j628" type="fixed"><parent link="l627"/><child link="l628"/></joint>
  <joint name="j629" type="fixed"><parent link="l628"/><child link="l629"/></joint>
  <joint name="j630" type="fixed"><parent link="l629"/><child link="l630"/></joint>
  <joint name="j631" type="fixed"><parent link="l630"/><child link="l631"/></joint>
  <joint name="j632" type="fixed"><parent link="l631"/><child link="l632"/></joint>
  <joint name="j633" type="fixed"><parent link="l632"/><child link="l633"/></joint>
  <joint name="j634" type="fixed"><parent link="l633"/><child link="l634"/></joint>
  <joint name="j635" type="fixed"><parent link="l634"/><child link="l635"/></joint>
  <joint name="j636" type="fixed"><parent link="l635"/><child link="l636"/></joint>
  <joint name="j637" type="fixed"><parent link="l636"/><child link="l637"/></joint>
  <joint name="j638" type="fixed"><parent link="l637"/><child link="l638"/></joint>
  <joint name="j639" type="fixed"><parent link="l638"/><child link="l639"/></joint>
  <joint name="j640" type="fixed"><parent link="l639"/><child link="l640"/></joint>
  <joint name="j641" type="fixed"><parent link="l640"/><child link="l641"/></joint>
  <joint name="j642" type="fixed"><parent link="l641"/><child link="l642"/></joint>
  <joint name="j643" type="fixed"><parent link="l642"/><child link="l643"/></joint>
  <joint name="j644" type="fixed"><parent link="l643"/><child link="l644"/></joint>
  <joint name="j645" type="fixed"><parent link="l644"/><child link="l645"/></joint>
  <joint name="j646" type="fixed"><parent link="l645"/><child link="l646"/></joint>
  <joint name="j647" type="fixed"><parent link="l646"/><child link="l647"/></joint>
  <joint name="j648" type="fixed"><parent link="l647"/><child link="l648"/></joint>
  <joint name="j649" type="fixed"><parent link="l648"/><child link="l649"/></joint>
  <joint name="j650" type="fixed"><parent link="l649"/><child link="l650"/></joint>
  <joint name="j651" type="fixed"><parent link="l650"/><child link="l651"/></joint>
  <joint name="j652" type="fixed"><parent link="l651"/><child link="l652"/></joint>
  <joint name="j653" type="fixed"><parent link="l652"/><child link="l653"/></joint>
  <joint name="j654" type="fixed"><parent link="l653"/><child link="l654"/></joint>
  <joint name="j655" type="fixed"><parent link="l654"/><child link="l655"/></joint>
  <joint name="j656" type="fixed"><parent link="l655"/><child link="l656"/></joint>
  <joint name="j657" type="fixed"><parent link="l656"/><child link="l657"/></joint>
  <joint name="j658" type="fixed"><parent link="l657"/><child link="l658"/></joint>
  <joint name="j659" type="fixed"><parent link="l658"/><child link="l659"/></joint>
  <joint name="j660" type="fixed"><parent link="l659"/><child link="l660"/></joint>
  <joint name="j661" type="fixed"><parent link="l660"/><child link="l661"/></joint>
  <joint name="j662" type="fixed"><parent link="l661"/><child link="l662"/></joint>
  <joint name="j663" type="fixed"><parent link="l662"/><child link="l663"/></joint>
  <joint name="j664" type="fixed"><parent link="l663"/><child link="l664"/></joint>
  <joint name="j665" type="fixed"><parent link="l664"/><child link="l665"/></joint>
  <joint name="j666" type="fixed"><parent link="l665"/><child link="l666"/></joint>
  <joint name="j667" type="fixed"><parent link="l666"/><child link="l667"/></joint>
  <joint name="j668" type="fixed"><parent link="l667"/><child link="l668"/></joint>
  <joint name="j669" type="fixed"><parent link="l668"/><child link="l669"/></joint>
  <joint name="j670" type="fixed"><parent link="l669"/><child link="l670"/></joint>
  <joint name="j671" type="fixed"><parent link="l670"/><child link="l671"/></joint>
  <joint name="j672" type="fixed"><parent link="l671"/><child link="l672"/></joint>
  <joint name="j673" type="fixed"><parent link="l672"/><child link="l673"/></joint>
  <joint name="j674" type="fixed"><parent link="l673"/><child link="l674"/></joint>
  <joint name="j675" type="fixed"><parent link="l674"/><child link="l675"/></joint>
  <joint name="j676" type="fixed"><parent link="l675"/><child link="l676"/></joint>
  <joint name="j677" type="fixed"><parent link="l676"/><child link="l677"/></joint>
  <joint name="j678" type="fixed"><parent link="l677"/><child link="l678"/></joint>
  <joint name="j679" type="fixed"><parent link="l678"/><child link="l679"/></joint>
  <joint name="j680" type="fixed"><parent link="l679"/><child link="l680"/></joint>
  <joint name="j681" type="fixed"><parent link="l680"/><child link="l681"/></joint>
  <joint name="j682" type="fixed"><parent link="l681"/><child link="l682"/></joint>
  <joint name="j683" type="fixed"><parent link="l682"/><child link="l683"/></joint>
  <joint name="j684" type="fixed"><parent link="l683"/><child link="l684"/></joint>
  <joint name="j685" type="fixed"><parent link="l684"/><child link="l685"/></joint>
  <joint name="j686" type="fixed"><parent link="l685"/><child link="l686"/></joint>
  <joint name="j687" type="fixed"><parent link="l686"/><child link="l687"/></joint>
  <joint name="j688" type="fixed"><parent link="l687"/><child link="l688"/></joint>
  <joint name="j689" type="fixed"><parent link="l688"/><child link="l689"/></joint>
  <joint name="j690" type="fixed"><parent link="l689"/><child link="l690"/></joint>
  <joint name="j691" type="fixed"><parent link="l690"/><child link="l691"/></joint>
  <joint name="j692" type="fixed"><parent link="l691"/><child link="l692"/></joint>
  <joint name="j693" type="fixed"><parent link="l692"/><child link="l693"/></joint>
  <joint name="j694" type="fixed"><parent link="l693"/><child link="l694"/></joint>
  <joint name="j695" type="fixed"><parent link="l694"/><child link="l695"/></joint>
  <joint name="j696" type="fixed"><parent link="l695"/><child link="l696"/></joint>
  <joint name="j697" type="fixed"><parent link="l696"/><child link="l697"/></joint>
  <joint name="j698" type="fixed"><parent link="l697"/><child link="l698"/></joint>
  <joint name="j699" type="fixed"><parent link="l698"/><child link="l699"/></joint>
  <joint name="j700" type="fixed"><parent link="l699"/><child link="l700"/></joint>
  <joint name="j701" type="fixed"><parent link="l700"/><child link="l701"/></joint>
  <joint name="j702" type="fixed"><parent link="l701"/><child link="l702"/></joint>
  <joint name="j703" type="fixed"><parent link="l702"/><child link="l703"/></joint>
  <joint name="j704" type="fixed"><parent link="l703"/><child link="l704"/></joint>
  <joint name="j705" type="fixed"><parent link="l704"/><child link="l705"/></joint>
  <joint name="j706" type="fixed"><parent link="l705"/><child link="l706"/></joint>
  <joint name="j707" type="fixed"><parent link="l706"/><child link="l707"/></joint>
  <joint name="j708" type="fixed"><parent link="l707"/><child link="l708"/></joint>
  <joint name="j709" type="fixed"><parent link="l708"/><child link="l709"/></joint>
  <joint name="j710" type="fixed"><parent link="l709"/><child link="l710"/></joint>
  <joint name="j711" type="fixed"><parent link="l710"/><child link="l711"/></joint>
  <joint name="j712" type="fixed"><parent link="l711"/><child link="l712"/></joint>
  <joint name="j713" type="fixed"><parent link="l712"/><child link="l713"/></joint>
  <joint name="j714" type="fixed"><parent link="l713"/><child link="l714"/></joint>
  <joint name="j715" type="fixed"><parent link="l714"/><child link="l715"/></joint>
  <joint name="j716" type="fixed"><parent link="l715"/><child link="l716"/></joint>
  <joint name="j717" type="fixed"><parent link="l716"/><child link="l717"/></joint>
  <joint name="j718" type="fixed"><parent link="l717"/><child link="l718"/></joint>
  <joint name="j719" type="fixed"><parent link="l718"/><child link="l719"/></joint>
  <joint name="j720" type="fixed"><parent link="l719"/><child link="l720"/></joint>
  <joint name="j721" type="fixed"><parent link="l720"/><child link="l721"/></joint>
  <joint name="j722" type="fixed"><parent link="l721"/><child link="l722"/></joint>
  <joint name="j723" type="fixed"><parent link="l722"/><child link="l723"/></joint>
  <joint name="j724" type="fixed"><parent link="l723"/><child link="l724"/></joint>
  <joint name="j725" type="fixed"><parent link="l724"/><child link="l725"/></joint>
  <joint name="j726" type="fixed"><parent link="l725"/><child link="l726"/></joint>
  <joint name="j727" type="fixed"><parent link="l726"/><child link="l727"/></joint>
  <joint name="j728" type="fixed"><parent link="l727"/><child link="l728"/></joint>
  <joint name="j729" type="fixed"><parent link="l728"/><child link="l729"/></joint>
  <joint name="j730" type="fixed"><parent link="l729"/><child link="l730"/></joint>
  <joint name="j731" type="fixed"><parent link="l730"/><child link="l731"/></joint>
  <joint name="j732" type="fixed"><parent link="l731"/><child link="l732"/></joint>
  <joint name="j733" type="fixed"><parent link="l732"/><child link="l733"/></joint>
  <joint name="j734" type="fixed"><parent link="l733"/><child link="l734"/></joint>
  <joint name="j735" type="fixed"><parent link="l734"/><child link="l735"/></joint>
  <joint name="j736" type="fixed"><parent link="l735"/><child link="l736"/></joint>
  <joint name="j737" type="fixed"><parent link="l736"/><child link="l737"/></joint>
  <joint name="j738" type="fixed"><parent link="l737"/><child link="l738"/></joint>
  <joint name="j739" type="fixed"><parent link="l738"/><child link="l739"/></joint>
  <joint name="j740" type="fixed"><parent link="l739"/><child link="l740"/></joint>
  <joint name="j741" type="fixed"><parent link="l740"/><child link="l741"/></joint>
  <joint name="j742" type="fixed"><parent link="l741"/><child link="l742"/></joint>
  <joint name="j743" type="fixed"><parent link="l742"/><child link="l743"/></joint>
  <joint name="j744" type="fixed"><parent link="l743"/><child link="l744"/></joint>
  <joint name="j745" type="fixed"><parent link="l744"/><child link="l745"/></joint>
  <joint name="j746" type="fixed"><parent link="l745"/><child link="l746"/></joint>
  <joint name="j747" type="fixed"><parent link="l746"/><child link="l747"/></joint>
  <joint name="j748" type="fixed"><parent link="l747"/><child link="l748"/></joint>
  <joint name="j749" type="fixed"><parent link="l748"/><child link="l749"/></joint>
  <joint name="j750" type="fixed"><parent link="l749"/><child link="l750"/></joint>
  <joint name="j751" type="fixed"><parent link="l750"/><child link="l751"/></joint>
  <joint name="j752" type="fixed"><parent link="l751"/><child link="l752"/></joint>
  <joint name="j753" type="fixed"><parent link="l752"/><child link="l753"/></joint>
  <joint name="j754" type="fixed"><parent link="l753"/><child link="l754"/></joint>
  <joint name="j755" type="fixed"><parent link="l754"/><child link="l755"/></joint>
  <joint name="j756" type="fixed"><parent link="l755"/><child link="l756"/></joint>
  <joint name="j757" type="fixed"><parent link="l756"/><child link="l757"/></joint>
  <joint name="j758" type="fixed"><parent link="l757"/><child link="l758"/></joint>
  <joint name="j759" type="fixed"><parent link="l758"/><child link="l759"/></joint>
  <joint name="j760" type="fixed"><parent link="l759"/><child link="l760"/></joint>
  <joint name="j761" type="fixed"><parent link="l760"/><child link="l761"/></joint>
  <joint name="j762" type="fixed"><parent link="l761"/><child link="l762"/></joint>
  <joint name="j763" type="fixed"><parent link="l762"/><child link="l763"/></joint>
  <joint name="j764" type="fixed"><parent link="l763"/><child link="l764"/></joint>
  <joint name="j765" type="fixed"><parent link="l764"/><child link="l765"/></joint>
  <joint name="j766" type="fixed"><parent link="l765"/><child link="l766"/></joint>
  <joint name="j767" type="fixed"><parent link="l766"/><child link="l767"/></joint>
  <joint name="j768" type="fixed"><parent link="l767"/><child link="l768"/></joint>
  <joint name="j769" type="fixed"><parent link="l768"/><child link="l769"/></joint>
  <joint name="j770" type="fixed"><parent link="l769"/><child link="l770"/></joint>
  <joint name="j771" type="fixed"><parent link="l770"/><child link="l771"/></joint>
  <joint name="j772" type="fixed"><parent link="l771"/><child link="l772"/></joint>
  <joint name="j773" type="fixed"><parent link="l772"/><child link="l773"/></joint>
  <joint name="j774" type="fixed"><parent link="l773"/><child link="l774"/></joint>
  <joint name="j775" type="fixed"><parent link="l774"/><child link="l775"/></joint>
  <joint name="j776" type="fixed"><parent link="l775"/><child link="l776"/></joint>
  <joint name="j777" type="fixed"><parent link="l776"/><child link="l777"/></joint>
  <joint name="j778" type="fixed"><parent link="l777"/><child link="l778"/></joint>
  <joint name="j779" type="fixed"><parent link="l778"/><child link="l779"/></joint>
  <joint name="j780" type="fixed"><parent link="l779"/><child link="l780"/></joint>
  <joint name="j781" type="fixed"><parent link="l780"/><child link="l781"/></joint>
  <joint name="j782" type="fixed"><parent link="l781"/><child link="l782"/></joint>
  <joint name="j783" type="fixed"><parent link="l782"/><child link="l783"/></joint>
  <joint name="j784" type="fixed"><parent link="l783"/><child link="l784"/></joint>
  <joint name="j785" type="fixed"><parent link="l784"/><child link="l785"/></joint>
  <joint name="j786" type="fixed"><parent link="l785"/><child link="l786"/></joint>
  <joint name="j787" type="fixed"><parent link="l786"/><child link="l787"/></joint>
  <joint name="j788" type="fixed"><parent link="l787"/><child link="l788"/></joint>
  <joint name="j789" type="fixed"><parent link="l788"/><child link="l789"/></joint>
  <joint name="j790" type="fixed"><parent link="l789"/><child link="l790"/></joint>
  <joint name="j791" type="fixed"><parent link="l790"/><child link="l791"/></joint>
  <joint name="j792" type="fixed"><parent link="l791"/><child link="l792"/></joint>
  <joint name="j793" type="fixed"><parent link="l792"/><child link="l793"/></joint>
  <joint name="j794" type="fixed"><parent link="l793"/><child link="l794"/></joint>
  <joint name="j795" type="fixed"><parent link="l794"/><child link="l795"/></joint>
  <joint name="j796" type="fixed"><parent link="l795"/><child link="l796"/></joint>
  <joint name="j797" type="fixed"><parent link="l796"/><child link="l797"/></joint>
  <joint name="j798" type="fixed"><parent link="l797"/><child link="l798"/></joint>
  <joint name="j799" type="fixed"><parent link="l798"/><child link="l799"/></joint>
  <joint name="j800" type="fixed"><parent link="l799"/><child link="l800"/></joint>
  <joint name="j801" type="fixed"><parent link="l800"/><child link="l801"/></joint>
  <joint name="j802" type="fixed"><parent link="l801"/><child link="l802"/></joint>
  <joint name="j803" type="fixed"><parent link="l802"/><child link="l803"/></joint>
  <joint name="j804" type="fixed"><parent link="l803"/><child link="l804"/></joint>
  <joint name="j805" type="fixed"><parent link="l804"/><child link="l805"/></joint>
  <joint name="j806" type="fixed"><parent link="l805"/><child link="l806"/></joint>
  <joint name="j807" type="fixed"><parent link="l806"/><child link="l807"/></joint>
  <joint name="j808" type="fixed"><parent link="l807"/><child link="l808"/></joint>
  <joint name="j809" type="fixed"><parent link="l808"/><child link="l809"/></joint>
  <joint name="j810" type="fixed"><parent link="l809"/><child link="l810"/></joint>
  <joint name="j811" type="fixed"><parent link="l810"/><child link="l811"/></joint>
  <joint name="j812" type="fixed"><parent link="l811"/><child link="l812"/></joint>
  <joint name="j813" type="fixed"><parent link="l812"/><child link="l813"/></joint>
  <joint name="j814" type="fixed"><parent link="l813"/><child link="l814"/></joint>
  <joint name="j815" type="fixed"><parent link="l814"/><child link="l815"/></joint>
  <joint name="j816" type="fixed"><parent link="l815"/><child link="l816"/></joint>
  <joint name="j817" type="fixed"><parent link="l816"/><child link="l817"/></joint>
  <joint name="j818" type="fixed"><parent link="l817"/><child link="l818"/></joint>
  <joint name="j819" type="fixed"><parent link="l818"/><child link="l819"/></joint>
  <joint name="j820" type="fixed"><parent link="l819"/><child link="l820"/></joint>
  <joint name="j821" type="fixed"><parent link="l820"/><child link="l821"/></joint>
  <joint name="j822" type="fixed"><parent link="l821"/><child link="l822"/></joint>
  <joint name="j823" type="fixed"><parent link="l822"/><child link="l823"/></joint>
  <joint name="j824" type="fixed"><parent link="l823"/><child link="l824"/></joint>
  <joint name="j825" type="fixed"><parent link="l824"/><child link="l825"/></joint>
  <joint name="j826" type="fixed"><parent link="l825"/><child link="l826"/></joint>
  <joint name="j827" type="fixed"><parent link="l826"/><child link="l827"/></joint>
  <joint name="j828" type="fixed"><parent link="l827"/><child link="l828"/></joint>
  <joint name="j829" type="fixed"><parent link="l828"/><child link="l829"/></joint>
  <joint name="j830" type="fixed"><parent link="l829"/><child link="l830"/></joint>
  <joint name="j831" type="fixed"><parent link="l830"/><child link="l831"/></joint>
  <joint name="j832" type="fixed"><parent link="l831"/><child link="l832"/></joint>
  <joint name="j833" type="fixed"><parent link="l832"/><child link="l833"/></joint>
  <joint name="j834" type="fixed"><parent link="l833"/><child link="l834"/></joint>
  <joint name="j835" type="fixed"><parent link="l834"/><child link="l835"/></joint>
  <joint name="j836" type="fixed"><parent link="l835"/><child link="l836"/></joint>
  <joint name="j837" type="fixed"><parent link="l836"/><child link="l837"/></joint>
  <joint name="j838" type="fixed"><parent link="l837"/><child link="l838"/></joint>
  <joint name="j839" type="fixed"><parent link="l838"/><child link="l839"/></joint>
  <joint name="j840" type="fixed"><parent link="l839"/><child link="l840"/></joint>
  <joint name="j841" type="fixed"><parent link="l840"/><child link="l841"/></joint>
  <joint name="j842" type="fixed"><parent link="l841"/><child link="l842"/></joint>
  <joint name="j843" type="fixed"><parent link="l842"/><child link="l843"/></joint>
  <joint name="j844" type="fixed"><parent link="l843"/><child link="l844"/></joint>
  <joint name="j845" type="fixed"><parent link="l844"/><child link="l845"/></joint>
  <joint name="j846" type="fixed"><parent link="l845"/><child link="l846"/></joint>
  <joint name="j847" type="fixed"><parent link="l846"/><child link="l847"/></joint>
  <joint name="j848" type="fixed"><parent link="l847"/><child link="l848"/></joint>
  <joint name="j849" type="fixed"><parent link="l848"/><child link="l849"/></joint>
  <joint name="j850" type="fixed"><parent link="l849"/><child link="l850"/></joint>
  <joint name="j851" type="fixed"><parent link="l850"/><child link="l851"/></joint>
  <joint name="j852" type="fixed"><parent link="l851"/><child link="l852"/></joint>
  <joint name="j853" type="fixed"><parent link="l852"/><child link="l853"/></joint>
  <joint name="j854" type="fixed"><parent link="l853"/><child link="l854"/></joint>
  <joint name="j855" type="fixed"><parent link="l854"/><child link="l855"/></joint>
  <joint name="j856" type="fixed"><parent link="l855"/><child link="l856"/></joint>
  <joint name="j857" type="fixed"><parent link="l856"/><child link="l857"/></joint>
  <joint name="j858" type="fixed"><parent link="l857"/><child link="l858"/></joint>
  <joint name="j859" type="fixed"><parent link="l858"/><child link="l859"/></joint>
  <joint name="j860" type="fixed"><parent link="l859"/><child link="l860"/></joint>
  <joint name="j861" type="fixed"><parent link="l860"/><child link="l861"/></joint>
  <joint name="j862" type="fixed"><parent link="l861"/><child link="l862"/></joint>
  <joint name="j863" type="fixed"><parent link="l862"/><child link="l863"/></joint>
  <joint name="j864" type="fixed"><parent link="l863"/><child link="l864"/></joint>
  <joint name="j865" type="fixed"><parent link="l864"/><child link="l865"/></joint>
  <joint name="j866" type="fixed"><parent link="l865"/><child link="l866"/></joint>
  <joint name="j867" type="fixed"><parent link="l866"/><child link="l867"/></joint>
  <joint name="j868" type="fixed"><parent link="l867"/><child link="l868"/></joint>
  <joint name="j869" type="fixed"><parent link="l868"/><child link="l869"/></joint>
  <joint name="j870" type="fixed"><parent link="l869"/><child link="l870"/></joint>
  <joint name="j871" type="fixed"><parent link="l870"/><child link="l871"/></joint>
  <joint name="j872" type="fixed"><parent link="l871"/><child link="l872"/></joint>
  <joint name="j873" type="fixed"><parent link="l872"/><child link="l873"/></joint>
  <joint name="j874" type="fixed"><parent link="l873"/><child link="l874"/></joint>
  <joint name="j875" type="fixed"><parent link="l874"/><child link="l875"/></joint>
  <joint name="j876" type="fixed"><parent link="l875"/><child link="l876"/></joint>
  <joint name="j877" type="fixed"><parent link="l876"/><child link="l877"/></joint>
  <joint name="j878" type="fixed"><parent link="l877"/><child link="l878"/></joint>
  <joint name="j879" type="fixed"><parent link="l878"/><child link="l879"/></joint>
  <joint name="j880" type="fixed"><parent link="l879"/><child link="l880"/></joint>
  <joint name="j881" type="fixed"><parent link="l880"/><child link="l881"/></joint>
  <joint name="j882" type="fixed"><parent link="l881"/><child link="l882"/></joint>
  <joint name="j883" type="fixed"><parent link="l882"/><child link="l883"/></joint>
  <joint name="j884" type="fixed"><parent link="l883"/><child link="l884"/></joint>
  <joint name="j885" type="fixed"><parent link="l884"/><child link="l885"/></joint>
  <joint name="j886" type="fixed"><parent link="l885"/><child link="l886"/></joint>
  <joint name="j887" type="fixed"><parent link="l886"/><child link="l887"/></joint>
  <joint name="j888" type="fixed"><parent link="l887"/><child link="l888"/></joint>
  <joint name="j889" type="fixed"><parent link="l888"/><child link="l889"/></joint>
  <joint name="j890" type="fixed"><parent link="l889"/><child link="l890"/></joint>
  <joint name="j891" type="fixed"><parent link="l890"/><child link="l891"/></joint>
  <joint name="j892" type="fixed"><parent link="l891"/><child link="l892"/></joint>
  <joint name="j893" type="fixed"><parent link="l892"/><child link="l893"/></joint>
  <joint name="j894" type="fixed"><parent link="l893"/><child link="l894"/></joint>
  <joint name="j895" type="fixed"><parent link="l894"/><child link="l895"/></joint>
  <joint name="j896" type="fixed"><parent link="l895"/><child link="l896"/></joint>
  <joint name="j897" type="fixed"><parent link="l896"/><child link="l897"/></joint>
  <joint name="j898" type="fixed"><parent link="l897"/><child link="l898"/></joint>
  <joint name="j899" type="fixed"><parent link="l898"/><child link="l899"/></joint>
  <joint name="j900" type="fixed"><parent link="l899"/><child link="l900"/></joint>
  <joint name="j901" type="fixed"><parent link="l900"/><child link="l901"/></joint>
  <joint name="j902" type="fixed"><parent link="l901"/><child link="l902"/></joint>
  <joint name="j903" type="fixed"><parent link="l902"/><child link="l903"/></joint>
  <joint name="j904" type="fixed"><parent link="l903"/><child link="l904"/></joint>
  <joint name="j905" type="fixed"><parent link="l904"/><child link="l905"/></joint>
  <joint name="j906" type="fixed"><parent link="l905"/><child link="l906"/></joint>
  <joint name="j907" type="fixed"><parent link="l906"/><child link="l907"/></joint>
  <joint name="j908" type="fixed"><parent link="l907"/><child link="l908"/></joint>
  <joint name="j909" type="fixed"><parent link="l908"/><child link="l909"/></joint>
  <joint name="j910" type="fixed"><parent link="l909"/><child link="l910"/></joint>
  <joint name="j911" type="fixed"><parent link="l910"/><child link="l911"/></joint>
  <joint name="j912" type="fixed"><parent link="l911"/><child link="l912"/></joint>
  <joint name="j913" type="fixed"><parent link="l912"/><child link="l913"/></joint>
  <joint name="j914" type="fixed"><parent link="l913"/><child link="l914"/></joint>
  <joint name="j915" type="fixed"><parent link="l914"/><child link="l915"/></joint>
  <joint name="j916" type="fixed"><parent link="l915"/><child link="l916"/></joint>
  <joint name="j917" type="fixed"><parent link="l916"/><child link="l917"/></joint>
  <joint name="j918" type="fixed"><parent link="l917"/><child link="l918"/></joint>
  <joint name="j919" type="fixed"><parent link="l918"/><child link="l919"/></joint>
  <joint name="j920" type="fixed"><parent link="l919"/><child link="l920"/></joint>
  <joint name="j921" type="fixed"><parent link="l920"/><child link="l921"/></joint>
  <joint name="j922" type="fixed"><parent link="l921"/><child link="l922"/></joint>
  <joint name="j923" type="fixed"><parent link="l922"/><child link="l923"/></joint>
  <joint name="j924" type="fixed"><parent link="l923"/><child link="l924"/></joint>
  <joint name="j925" type="fixed"><parent link="l924"/><child link="l925"/></joint>
  <joint name="j926" type="fixed"><parent link="l925"/><child link="l926"/></joint>
  <joint name="j927" type="fixed"><parent link="l926"/><child link="l927"/></joint>
  <joint name="j928" type="fixed"><parent link="l927"/><child link="l928"/></joint>
  <joint name="j929" type="fixed"><parent link="l928"/><child link="l929"/></joint>
  <joint name="j930" type="fixed"><parent link="l929"/><child link="l930"/></joint>
  <joint name="j931" type="fixed"><parent link="l930"/><child link="l931"/></joint>
  <joint name="j932" type="fixed"><parent link="l931"/><child link="l932"/></joint>
  <joint name="j933" type="fixed"><parent link="l932"/><child link="l933"/></joint>
  <joint name="j934" type="fixed"><parent link="l933"/><child link="l934"/></joint>
  <joint name="j935" type="fixed"><parent link="l934"/><child link="l935"/></joint>
  <joint name="j936" type="fixed"><parent link="l935"/><child link="l936"/></joint>
  <joint name="j937" type="fixed"><parent link="l936"/><child link="l937"/></joint>
  <joint name="j938" type="fixed"><parent link="l937"/><child link="l938"/></joint>
  <joint name="j939" type="fixed"><parent link="l938"/><child link="l939"/></joint>
  <joint name="j940" type="fixed"><parent link="l939"/><child link="l940"/></joint>
  <joint name="j941" type="fixed"><parent link="l940"/><child link="l941"/></joint>
  <joint name="j942" type="fixed"><parent link="l941"/><child link="l942"/></joint>
  <joint name="j943" type="fixed"><parent link="l942"/><child link="l943"/></joint>
  <joint name="j944" type="fixed"><parent link="l943"/><child link="l944"/></joint>
  <joint name="j945" type="fixed"><parent link="l944"/><child link="l945"/></joint>
  <joint name="j946" type="fixed"><parent link="l945"/><child link="l946"/></joint>
  <joint name="j947" type="fixed"><parent link="l946"/><child link="l947"/></joint>
  <joint name="j948" type="fixed"><parent link="l947"/><child link="l948"/></joint>
  <joint name="j949" type="fixed"><parent link="l948"/><child link="l949"/></joint>
  <joint name="j950" type="fixed"><parent link="l949"/><child link="l950"/></joint>
  <joint name="j951" type="fixed"><parent link="l950"/><child link="l951"/></joint>
  <joint name="j952" type="fixed"><parent link="l951"/><child link="l952"/></joint>
  <joint name="j953" type="fixed"><parent link="l952"/><child link="l953"/></joint>
  <joint name="j954" type="fixed"><parent link="l953"/><child link="l954"/></joint>
  <joint name="j955" type="fixed"><parent link="l954"/><child link="l955"/></joint>
  <joint name="j956" type="fixed"><parent link="l955"/><child link="l956"/></joint>
  <joint name="j957" type="fixed"><parent link="l956"/><child link="l957"/></joint>
  <joint name="j958" type="fixed"><parent link="l957"/><child link="l958"/></joint>
  <joint name="j959" type="fixed"><parent link="l958"/><child link="l959"/></joint>
  <joint name="j960" type="fixed"><parent link="l959"/><child link="l960"/></joint>
  <joint name="j961" type="fixed"><parent link="l960"/><child link="l961"/></joint>
  <joint name="j962" type="fixed"><parent link="l961"/><child link="l962"/></joint>
  <joint name="j963" type="fixed"><parent link="l962"/><child link="l963"/></joint>
  <joint name="j964" type="fixed"><parent link="l963"/><child link="l964"/></joint>
  <joint name="j965" type="fixed"><parent link="l964"/><child link="l965"/></joint>
  <joint name="j966" type="fixed"><parent link="l965"/><child link="l966"/></joint>
  <joint name="j967" type="fixed"><parent link="l966"/><child link="l967"/></joint>
  <joint name="j968" type="fixed"><parent link="l967"/><child link="l968"/></joint>
  <joint name="j969" type="fixed"><parent link="l968"/><child link="l969"/></joint>
  <joint name="j970" type="fixed"><parent link="l969"/><child link="l970"/></joint>
  <joint name="j971" type="fixed"><parent link="l970"/><child link="l971"/></joint>
  <joint name="j972" type="fixed"><parent link="l971"/><child link="l972"/></joint>
  <joint name="j973" type="fixed"><parent link="l972"/><child link="l973"/></joint>
  <joint name="j974" type="fixed"><parent link="l973"/><child link="l974"/></joint>
  <joint name="j975" type="fixed"><parent link="l974"/><child link="l975"/></joint>
  <joint name="j976" type="fixed"><parent link="l975"/><child link="l976"/></joint>
  <joint name="j977" type="fixed"><parent link="l976"/><child link="l977"/></joint>
  <joint name="j978" type="fixed"><parent link="l977"/><child link="l978"/></joint>
  <joint name="j979" type="fixed"><parent link="l978"/><child link="l979"/></joint>
  <joint name="j980" type="fixed"><parent link="l979"/><child link="l980"/></joint>
  <joint name="j981" type="fixed"><parent link="l980"/><child link="l981"/></joint>
  <joint name="j982" type="fixed"><parent link="l981"/><child link="l982"/></joint>
  <joint name="j983" type="fixed"><parent link="l982"/><child link="l983"/></joint>
  <joint name="j984" type="fixed"><parent link="l983"/><child link="l984"/></joint>
  <joint name="j985" type="fixed"><parent link="l984"/><child link="l985"/></joint>
  <joint name="j986" type="fixed"><parent link="l985"/><child link="l986"/></joint>
  <joint name="j987" type="fixed"><parent link="l986"/><child link="l987"/></joint>
  <joint name="j988" type="fixed"><parent link="l987"/><child link="l988"/></joint>
  <joint name="j989" type="fixed"><parent link="l988"/><child link="l989"/></joint>
  <joint name="j990" type="fixed"><parent link="l989"/><child link="l990"/></joint>
  <joint name="j991" type="fixed"><parent link="l990"/><child link="l991"/></joint>
  <joint name="j992" type="fixed"><parent link="l991"/><child link="l992"/></joint>
  <joint name="j993" type="fixed"><parent link="l992"/><child link="l993"/></joint>
  <joint name="j994" type="fixed"><parent link="l993"/><child link="l994"/></joint>
  <joint name="j995" type="fixed"><parent link="l994"/><child link="l995"/></joint>
  <joint name="j996" type="fixed"><parent link="l995"/><child link="l996"/></joint>
  <joint name="j997" type="fixed"><parent link="l996"/><child link="l997"/></joint>
  <joint name="j998" type="fixed"><parent link="l997"/><child link="l998"/></joint>
  <joint name="j999" type="fixed"><parent link="l998"/><child link="l999"/></joint>
  <joint name="j1000" type="fixed"><parent link="l999"/><child link="l1000"/></joint>
  <joint name="j1001" type="fixed"><parent link="l1000"/><child link="l1001"/></joint>
  <joint name="j1002" type="fixed"><parent link="l1001"/><child link="l1002"/></joint>
  <joint name="j1003" type="fixed"><parent link="l1002"/><child link="l1003"/></joint>
  <joint name="j1004" type="fixed"><parent link="l1003"/><child link="l1004"/></joint>
  <joint name="j1005" type="fixed"><parent link="l1004"/><child link="l1005"/></joint>
  <joint name="j1006" type="fixed"><parent link="l1005"/><child link="l1006"/></joint>
  <joint name="j1007" type="fixed"><parent link="l1006"/><child link="l1007"/></joint>
  <joint name="j1008" type="fixed"><parent link="l1007"/><child link="l1008"/></joint>
  <joint name="j1009" type="fixed"><parent link="l1008"/><child link="l1009"/></joint>
  <joint name="j1010" type="fixed"><parent link="l1009"/><child link="l1010"/></joint>
  <joint name="j1011" type="fixed"><parent link="l1010"/><child link="l1011"/></joint>
  <joint name="j1012" type="fixed"><parent link="l1011"/><child link="l1012"/></joint>
  <joint name="j1013" type="fixed"><parent link="l1012"/><child link="l1013"/></joint>
  <joint name="j1014" type="fixed"><parent link="l1013"/><child link="l1014"/></joint>
  <joint name="j1015" type="fixed"><parent link="l1014"/><child link="l1015"/></joint>
  <joint name="j1016" type="fixed"><parent link="l1015"/><child link="l1016"/></joint>
  <joint name="j1017" type="fixed"><parent link="l1016"/><child link="l1017"/></joint>
  <joint name="j1018" type="fixed"><parent link="l1017"/><child link="l1018"/></joint>
  <joint name="j1019" type="fixed"><parent link="l1018"/><child link="l1019"/></joint>
  <joint name="j1020" type="fixed"><parent link="l1019"/><child link="l1020"/></joint>
  <joint name="j1021" type="fixed"><parent link="l1020"/><child link="l1021"/></joint>
  <joint name="j1022" type="fixed"><parent link="l1021"/><child link="l1022"/></joint>
  <joint name="j1023" type="fixed"><parent link="l1022"/><child link="l1023"/></joint>
  <joint name="j1024" type="fixed"><parent link="l1023"/><child link="l1024"/></joint>
  <joint name="j1025" type="fixed"><parent link="l1024"/><child link="l1025"/></joint>
  <joint name="j1026" type="fixed"><parent link="l1025"/><child link="l1026"/></joint>
  <joint name="j1027" type="fixed"><parent link="l1026"/><child link="l1027"/></joint>
  <joint name="j1028" type="fixed"><parent link="l1027"/><child link="l1028"/></joint>
  <joint name="j1029" type="fixed"><parent link="l1028"/><child link="l1029"/></joint>
  <joint name="j1030" type="fixed"><parent link="l1029"/><child link="l1030"/></joint>
  <joint name="j1031" type="fixed"><parent link="l1030"/><child link="l1031"/></joint>
  <joint name="j1032" type="fixed"><parent link="l1031"/><child link="l1032"/></joint>
  <joint name="j1033" type="fixed"><parent link="l1032"/><child link="l1033"/></joint>
  <joint name="j1034" type="fixed"><parent link="l1033"/><child link="l1034"/></joint>
  <joint name="j1035" type="fixed"><parent link="l1034"/><child link="l1035"/></joint>
  <joint name="j1036" type="fixed"><parent link="l1035"/><child link="l1036"/></joint>
  <joint name="j1037" type="fixed"><parent link="l1036"/><child link="l1037"/></joint>
  <joint name="j1038" type="fixed"><parent link="l1037"/><child link="l1038"/></joint>
  <joint name="j1039" type="fixed"><parent link="l1038"/><child link="l1039"/></joint>
  <joint name="j1040" type="fixed"><parent link="l1039"/><child link="l1040"/></joint>
  <joint name="j1041" type="fixed"><parent link="l1040"/><child link="l1041"/></joint>
  <joint name="j1042" type="fixed"><parent link="l1041"/><child link="l1042"/></joint>
  <joint name="j1043" type="fixed"><parent link="l1042"/><child link="l1043"/></joint>
  <joint name="j1044" type="fixed"><parent link="l1043"/><child link="l1044"/></joint>
  <joint name="j1045" type="fixed"><parent link="l1044"/><child link="l1045"/></joint>
  <joint name="j1046" type="fixed"><parent link="l1045"/><child link="l1046"/></joint>
  <joint name="j1047" type="fixed"><parent link="l1046"/><child link="l1047"/></joint>
  <joint name="j1048" type="fixed"><parent link="l1047"/><child link="l1048"/></joint>
  <joint name="j1049" type="fixed"><parent link="l1048"/><child link="l1049"/></joint>
  <joint name="j1050" type="fixed"><parent link="l1049"/><child link="l1050"/></joint>
  <joint name="j1051" type="fixed"><parent link="l1050"/><child link="l1051"/></joint>
  <joint name="j1052" type="fixed"><parent link="l1051"/><child link="l1052"/></joint>
  <joint name="j1053" type="fixed"><parent link="l1052"/><child link="l1053"/></joint>
  <joint name="j1054" type="fixed"><parent link="l1053"/><child link="l1054"/></joint>
  <joint name="j1055" type="fixed"><parent link="l1054"/><child link="l1055"/></joint>
  <joint name="j1056" type="fixed"><parent link="l1055"/><child link="l1056"/></joint>
  <joint name="j1057" type="fixed"><parent link="l1056"/><child link="l1057"/></joint>
  <joint name="j1058" type="fixed"><parent link="l1057"/><child link="l1058"/></joint>
  <joint name="j1059" type="fixed"><parent link="l1058"/><child link="l1059"/></joint>
  <joint name="j1060" type="fixed"><parent link="l1059"/><child link="l1060"/></joint>
  <joint name="j1061" type="fixed"><parent link="l1060"/><child link="l1061"/></joint>
  <joint name="j1062" type="fixed"><parent link="l1061"/><child link="l1062"/></joint>
  <joint name="j1063" type="fixed"><parent link="l1062"/><child link="l1063"/></joint>
  <joint name="j1064" type="fixed"><parent link="l1063"/><child link="l1064"/></joint>
  <joint name="j1065" type="fixed"><parent link="l1064"/><child link="l1065"/></joint>
  <joint name="j1066" type="fixed"><parent link="l1065"/><child link="l1066"/></joint>
  <joint name="j1067" type="fixed"><parent link="l1066"/><child link="l1067"/></joint>
  <joint name="j1068" type="fixed"><parent link="l1067"/><child link="l1068"/></joint>
  <joint name="j1069" type="fixed"><parent link="l1068"/><child link="l1069"/></joint>
  <joint name="j1070" type="fixed"><parent link="l1069"/><child link="l1070"/></joint>
  <joint name="j1071" type="fixed"><parent link="l1070"/><child link="l1071"/></joint>
  <joint name="j1072" type="fixed"><parent link="l1071"/><child link="l1072"/></joint>
  <joint name="j1073" type="fixed"><parent link="l1072"/><child link="l1073"/></joint>
  <joint name="j1074" type="fixed"><parent link="l1073"/><child link="l1074"/></joint>
  <joint name="j1075" type="fixed"><parent link="l1074"/><child link="l1075"/></joint>
  <joint name="j1076" type="fixed"><parent link="l1075"/><child link="l1076"/></joint>
  <joint name="j1077" type="fixed"><parent link="l1076"/><child link="l1077"/></joint>
  <joint name="j1078" type="fixed"><parent link="l1077"/><child link="l1078"/></joint>
  <joint name="j1079" type="fixed"><parent link="l1078"/><child link="l1079"/></joint>
  <joint name="j1080" type="fixed"><parent link="l1079"/><child link="l1080"/></joint>
  <joint name="j1081" type="fixed"><parent link="l1080"/><child link="l1081"/></joint>
  <joint name="j1082" type="fixed"><parent link="l1081"/><child link="l1082"/></joint>
  <joint name="j1083" type="fixed"><parent link="l1082"/><child link="l1083"/></joint>
  <joint name="j1084" type="fixed"><parent link="l1083"/><child link="l1084"/></joint>
  <joint name="j1085" type="fixed"><parent link="l1084"/><child link="l1085"/></joint>
  <joint name="j1086" type="fixed"><parent link="l1085"/><child link="l1086"/></joint>
  <joint name="j1087" type="fixed"><parent link="l1086"/><child link="l1087"/></joint>
  <joint name="j1088" type="fixed"><parent link="l1087"/><child link="l1088"/></joint>
  <joint name="j1089" type="fixed"><parent link="l1088"/><child link="l1089"/></joint>
  <joint name="j1090" type="fixed"><parent link="l1089"/><child link="l1090"/></joint>
  <joint name="j1091" type="fixed"><parent link="l1090"/><child link="l1091"/></joint>
  <joint name="j1092" type="fixed"><parent link="l1091"/><child link="l1092"/></joint>
  <joint name="j1093" type="fixed"><parent link="l1092"/><child link="l1093"/></joint>
  <joint name="j1094" type="fixed"><parent link="l1093"/><child link="l1094"/></joint>
  <joint name="j1095" type="fixed"><parent link="l1094"/><child link="l1095"/></joint>
  <joint name="j1096" type="fixed"><parent link="l1095"/><child link="l1096"/></joint>
  <joint name="j1097" type="fixed"><parent link="l1096"/><child link="l1097"/></joint>
  <joint name="j1098" type="fixed"><parent link="l1097"/><child link="l1098"/></joint>
  <joint name="j1099" type="fixed"><parent link="l1098"/><child link="l1099"/></joint>
</robot>
