<?xml version='1.0' encoding='ISO-8859-1'?>
<dataset>
<name>facetoon</name>
<images>
  <image file='n.jpg'>
    <box top='119' left='126' width='260' height='275'>
      <part name='00' x='126' y='183'/>
      <part name='01' x='128' y='218'/>
      <part name='02' x='131' y='252'/>
      <part name='03' x='134' y='286'/>
      <part name='04' x='145' y='319'/>
      <part name='05' x='168' y='344'/>
      <part name='06' x='196' y='365'/>
      <part name='07' x='225' y='384'/>
      <part name='08' x='258' y='393'/>
      <part name='09' x='290' y='384'/>
      <part name='10' x='319' y='365'/>
      <part name='11' x='346' y='344'/>
      <part name='12' x='368' y='319'/>
      <part name='13' x='378' y='286'/>
      <part name='14' x='381' y='252'/>
      <part name='15' x='384' y='218'/>
      <part name='16' x='386' y='183'/>
      <part name='17' x='153' y='142'/>
      <part name='18' x='171' y='124'/>
      <part name='19' x='190' y='121'/>
      <part name='20' x='208' y='128'/>
      <part name='21' x='226' y='133'/>
      <part name='22' x='286' y='130'/>
      <part name='23' x='304' y='125'/>
      <part name='24' x='322' y='119'/>
      <part name='25' x='341' y='121'/>
      <part name='26' x='359' y='139'/>
      <part name='27' x='256' y='165'/>
      <part name='28' x='256' y='188'/>
      <part name='29' x='256' y='212'/>
      <part name='30' x='256' y='235'/>
      <part name='31' x='229' y='252'/>
      <part name='32' x='239' y='256'/>
      <part name='33' x='256' y='258'/>
      <part name='34' x='273' y='256'/>
      <part name='35' x='283' y='252'/>
      <part name='36' x='178' y='169'/>
      <part name='37' x='193' y='163'/>
      <part name='38' x='207' y='160'/>
      <part name='39' x='222' y='174'/>
      <part name='40' x='207' y='177'/>
      <part name='41' x='193' y='178'/>
      <part name='42' x='290' y='175'/>
      <part name='43' x='305' y='162'/>
      <part name='44' x='319' y='164'/>
      <part name='45' x='334' y='170'/>
      <part name='46' x='319' y='179'/>
      <part name='47' x='305' y='178'/>
      <part name='48' x='202' y='304'/>
      <part name='49' x='224' y='294'/>
      <part name='50' x='245' y='289'/>
      <part name='51' x='256' y='291'/>
      <part name='52' x='268' y='289'/>
      <part name='53' x='289' y='293'/>
      <part name='54' x='311' y='303'/>
      <part name='55' x='289' y='318'/>
      <part name='56' x='273' y='322'/>
      <part name='57' x='257' y='323'/>
      <part name='58' x='241' y='322'/>
      <part name='59' x='224' y='319'/>
      <part name='60' x='211' y='305'/>
      <part name='61' x='234' y='305'/>
      <part name='62' x='256' y='305'/>
      <part name='63' x='279' y='304'/>
      <part name='64' x='302' y='304'/>
      <part name='65' x='279' y='306'/>
      <part name='66' x='257' y='306'/>
      <part name='67' x='234' y='306'/>
    </box>
  </image>
</images>
</dataset>
