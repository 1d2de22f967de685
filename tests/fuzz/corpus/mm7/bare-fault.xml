<s:Envelope xmlns:s="http://schemas.xmlsoap.org/soap/envelope/"><s:Body><s:Fault><s:faultcode>s:Server</s:faultcode><faultstring>down</faultstring></s:Fault></s:Body></s:Envelope>
