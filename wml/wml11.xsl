<?xml version="1.0" encoding="UTF-8"?>
<!--
 Copyright (c) 2026 The LiveMail authors

 Permission to use, copy, modify, and distribute this software for any
 purpose with or without fee is hereby granted, provided that the above
 copyright notice and this permission notice appear in all copies.

 THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
 WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
 MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
 ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
 WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
 ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
 OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.

 Page documents (wml/README) to WML 1.1 decks of one card, valid against
 the WAP Forum WML 1.1 DTD and small enough for Kannel's compiler and a
 1400-byte deck. User strings arrive with '$' already doubled.
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform">

<xsl:output method="xml" encoding="UTF-8" indent="no"
    doctype-public="-//WAPFORUM//DTD WML 1.1//EN"
    doctype-system="http://www.wapforum.org/DTD/wml_1.1.xml"/>

<xsl:strip-space elements="*"/>

<!-- base-url, path, query and the URL session (WAP browsers without
     cookies carry it in every link). -->
<xsl:template name="url">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:value-of select="concat(/page/@base, $path)"/>
	<xsl:if test="$query != '' or /page/@session">
		<xsl:text>?</xsl:text>
		<xsl:value-of select="$query"/>
		<xsl:if test="$query != '' and /page/@session">&amp;</xsl:if>
		<xsl:if test="/page/@session">
			<xsl:value-of select="concat('s=', /page/@session)"/>
		</xsl:if>
	</xsl:if>
</xsl:template>

<xsl:template name="link">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:param name="label"/>
	<a>
		<xsl:attribute name="href">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="$path"/>
				<xsl:with-param name="query" select="$query"/>
			</xsl:call-template>
		</xsl:attribute>
		<xsl:value-of select="$label"/>
	</a>
</xsl:template>

<xsl:template name="title">
	<xsl:choose>
		<xsl:when test="/page/@name = 'home'">LiveMail</xsl:when>
		<xsl:when test="/page/@name = 'signin'">Sign in</xsl:when>
		<xsl:when test="/page/@name = 'signup'">Sign up</xsl:when>
		<xsl:when test="/page/@name = 'verify'">Your code</xsl:when>
		<xsl:when test="/page/@name = 'characters'">Characters</xsl:when>
		<xsl:when test="/page/@name = 'compose'">New message</xsl:when>
		<xsl:when test="/page/@name = 'progress'">Sending</xsl:when>
		<xsl:when test="/page/@name = 'message' and
		    /page/message/@preview">Preview</xsl:when>
		<xsl:when test="/page/@name = 'message'">Message</xsl:when>
		<xsl:when test="/page/@name = 'inbox'">Inbox</xsl:when>
		<xsl:when test="/page/@name = 'outbox'">Sent</xsl:when>
		<xsl:otherwise>LiveMail</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template match="/page">
	<wml>
		<card id="c">
			<xsl:attribute name="title">
				<xsl:call-template name="title"/>
			</xsl:attribute>
			<xsl:if test="@name = 'home' or @name = 'signin'">
				<!-- Forget earlier decks' variables (a PIN). -->
				<xsl:attribute name="newcontext">true</xsl:attribute>
			</xsl:if>
			<xsl:if test="@name = 'progress' and message/@refresh">
				<xsl:attribute name="ontimer">
					<xsl:call-template name="url">
						<xsl:with-param name="path"
						    select="concat('/p/', message/@token)"/>
					</xsl:call-template>
				</xsl:attribute>
				<timer value="{message/@refresh * 10}"/>
			</xsl:if>
			<xsl:apply-templates select="notice"/>
			<xsl:apply-templates select="." mode="body"/>
			<xsl:if test="@name != 'home'">
				<p>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/'"/>
						<xsl:with-param name="label" select="'Home'"/>
					</xsl:call-template>
				</p>
			</xsl:if>
		</card>
	</wml>
</xsl:template>

<xsl:template match="notice">
	<p><b><xsl:value-of select="."/></b></p>
</xsl:template>

<!-- A form's submit link: postfields name the inputs' variables. -->
<xsl:template name="submit">
	<xsl:param name="path"/>
	<xsl:param name="label"/>
	<xsl:param name="fields"/>
	<xsl:param name="query" select="''"/>
	<anchor>
		<xsl:value-of select="$label"/>
		<go method="post">
			<xsl:attribute name="href">
				<xsl:call-template name="url">
					<xsl:with-param name="path" select="$path"/>
					<xsl:with-param name="query" select="$query"/>
				</xsl:call-template>
			</xsl:attribute>
			<xsl:call-template name="postfields">
				<xsl:with-param name="list" select="$fields"/>
			</xsl:call-template>
			<xsl:if test="/page/@csrf">
				<postfield name="csrf" value="{/page/@csrf}"/>
			</xsl:if>
		</go>
	</anchor>
</xsl:template>

<!-- "a b c": one postfield per name, its value the variable $(name). -->
<xsl:template name="postfields">
	<xsl:param name="list"/>
	<xsl:variable name="name" select="substring-before(
	    concat(normalize-space($list), ' '), ' ')"/>
	<xsl:if test="$name != ''">
		<postfield name="{$name}" value="$({$name})"/>
		<xsl:call-template name="postfields">
			<xsl:with-param name="list"
			    select="substring-after(normalize-space($list), ' ')"/>
		</xsl:call-template>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'home']" mode="body">
	<p>Talking faces for your phone.<br/>
	<xsl:call-template name="link">
		<xsl:with-param name="path" select="'/c'"/>
		<xsl:with-param name="label" select="'Characters'"/>
	</xsl:call-template>
	<br/>
	<xsl:choose>
		<xsl:when test="@user">
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/inbox'"/>
				<xsl:with-param name="label" select="'Inbox'"/>
			</xsl:call-template>
			<br/>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/outbox'"/>
				<xsl:with-param name="label" select="'Sent'"/>
			</xsl:call-template>
			<br/>
			<xsl:call-template name="submit">
				<xsl:with-param name="path" select="'/signout'"/>
				<xsl:with-param name="label" select="'Sign out'"/>
			</xsl:call-template>
			<br/><xsl:value-of select="@user"/>
		</xsl:when>
		<xsl:otherwise>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/signin'"/>
				<xsl:with-param name="label" select="'Sign in'"/>
			</xsl:call-template>
			<br/>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/signup'"/>
				<xsl:with-param name="label" select="'Sign up'"/>
			</xsl:call-template>
		</xsl:otherwise>
	</xsl:choose>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'signin' or @name = 'signup']"
    mode="body">
	<xsl:variable name="f" select="signin | signup"/>
	<p>Phone number:<br/>
	<input name="n" type="text" maxlength="16" value="{$f/@msisdn}"/><br/>
	<xsl:text>PIN:</xsl:text><br/>
	<input name="pin" type="password" format="*N" maxlength="8"/><br/>
	<xsl:call-template name="submit">
		<xsl:with-param name="path" select="concat('/', @name)"/>
		<xsl:with-param name="label">
			<xsl:call-template name="title"/>
		</xsl:with-param>
		<xsl:with-param name="fields" select="'n pin'"/>
	</xsl:call-template>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'verify']" mode="body">
	<p>We sent a code to <xsl:value-of select="verify/@msisdn"/>.<br/>
	<xsl:text>Code:</xsl:text><br/>
	<input name="code" type="text" format="*N" maxlength="8"/><br/>
	<xsl:call-template name="submit">
		<xsl:with-param name="path" select="'/verify'"/>
		<xsl:with-param name="label" select="'Confirm'"/>
		<xsl:with-param name="fields" select="'code'"/>
		<xsl:with-param name="query" select="concat('n=', verify/@q)"/>
	</xsl:call-template>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'characters']" mode="body">
	<p>
	<xsl:for-each select="list/character">
		<a>
			<xsl:attribute name="href">
				<xsl:call-template name="url">
					<xsl:with-param name="path" select="'/compose'"/>
					<xsl:with-param name="query"
					    select="concat('c=', @id)"/>
				</xsl:call-template>
			</xsl:attribute>
			<xsl:if test="@thumb">
				<xsl:call-template name="thumb"/>
			</xsl:if>
			<xsl:value-of select="@name"/>
		</a>
		<br/>
	</xsl:for-each>
	<xsl:if test="not(list/character)">No characters yet.<br/></xsl:if>
	<xsl:call-template name="pager"/>
	</p>
</xsl:template>

<!-- A character's preview; private ones need the session. -->
<xsl:template name="thumb">
	<img alt="">
		<xsl:attribute name="src">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="concat('/c/',
				    @id, '/preview.', @thumb)"/>
			</xsl:call-template>
		</xsl:attribute>
	</img>
</xsl:template>

<xsl:template name="pager">
	<xsl:if test="list/@next">
		<xsl:call-template name="link">
			<xsl:with-param name="path" select="concat('/', /page/@path)"/>
			<xsl:with-param name="query"
			    select="concat('o=', list/@next)"/>
			<xsl:with-param name="label" select="'More'"/>
		</xsl:call-template>
		<br/>
	</xsl:if>
	<xsl:if test="list/@prev">
		<xsl:call-template name="link">
			<xsl:with-param name="path" select="concat('/', /page/@path)"/>
			<xsl:with-param name="query"
			    select="concat('o=', list/@prev)"/>
			<xsl:with-param name="label" select="'First'"/>
		</xsl:call-template>
		<br/>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'compose']" mode="body">
	<xsl:choose>
		<xsl:when test="compose/character">
			<xsl:variable name="c" select="compose/character"/>
			<p>
			<xsl:for-each select="$c[@thumb]">
				<xsl:call-template name="thumb"/>
			</xsl:for-each>
			<xsl:value-of select="$c/@name"/><br/>
			<xsl:text>To:</xsl:text><br/>
			<input name="to" type="text" maxlength="254"
			    value="{compose/@to}"/><br/>
			<xsl:text>Text:</xsl:text><br/>
			<input name="text" type="text" maxlength="1000"
			    value="{compose/@text}"/><br/>
			<xsl:text>Voice:</xsl:text><br/>
			<select name="voice" value="{compose/@voice}">
				<option value="">The usual voice</option>
				<xsl:for-each select="compose/voice">
					<option value="{@id}">
						<xsl:value-of select="@label"/>
					</option>
				</xsl:for-each>
			</select><br/>
			<xsl:call-template name="submit">
				<xsl:with-param name="path" select="'/send'"/>
				<xsl:with-param name="label" select="'Send'"/>
				<xsl:with-param name="fields" select="'to text voice'"/>
				<xsl:with-param name="query"
				    select="concat('c=', $c/@id)"/>
			</xsl:call-template>
			<br/>
			<xsl:call-template name="submit">
				<xsl:with-param name="path" select="'/send'"/>
				<xsl:with-param name="label" select="'Preview'"/>
				<xsl:with-param name="fields" select="'to text voice'"/>
				<xsl:with-param name="query"
				    select="concat('c=', $c/@id, '&amp;preview=1')"/>
			</xsl:call-template>
			</p>
		</xsl:when>
		<xsl:when test="not(/page/@user)">
			<p>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/signin'"/>
				<xsl:with-param name="label" select="'Sign in'"/>
			</xsl:call-template>
			</p>
		</xsl:when>
		<xsl:otherwise>
			<p>Pick a character first.<br/>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/c'"/>
				<xsl:with-param name="label" select="'Characters'"/>
			</xsl:call-template>
			</p>
		</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template name="state">
	<xsl:param name="m"/>
	<xsl:choose>
		<xsl:when test="$m/@state = 'queued'">Waiting</xsl:when>
		<xsl:when test="$m/@state = 'rendering'">
			<xsl:value-of select="concat('Rendering ',
			    $m/@progress, '%')"/>
		</xsl:when>
		<xsl:when test="$m/@state = 'ready'">Ready</xsl:when>
		<xsl:otherwise>Failed</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template match="page[@name = 'progress']" mode="body">
	<p>
	<xsl:call-template name="state">
		<xsl:with-param name="m" select="message"/>
	</xsl:call-template>
	<br/>
	<xsl:if test="message/@reason != ''">
		<xsl:value-of select="message/@reason"/><br/>
	</xsl:if>
	<xsl:call-template name="link">
		<xsl:with-param name="path"
		    select="concat('/m/', message/@token)"/>
		<xsl:with-param name="label" select="'View message'"/>
	</xsl:call-template>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'message']" mode="body">
	<xsl:variable name="m" select="message"/>
	<!-- A preview's media are its sender's only: a phone without
	     cookies needs its session on them too. -->
	<xsl:variable name="sq">
		<xsl:if test="$m/@preview and /page/@session">
			<xsl:value-of select="concat('?s=', /page/@session)"/>
		</xsl:if>
	</xsl:variable>
	<p>
	<xsl:choose>
		<xsl:when test="$m/media[@kind = 'wbmp']">
			<img alt="{$m/@character}" src="{concat(/page/@base,
			    '/m/', $m/@token, '.wbmp', $sq)}"/><br/>
		</xsl:when>
		<xsl:when test="$m/media[@kind = 'gif']">
			<img alt="{$m/@character}" src="{concat(/page/@base,
			    '/m/', $m/@token, '.gif', $sq)}"/><br/>
		</xsl:when>
		<xsl:otherwise>
			<xsl:value-of select="$m/@character"/>:
			<xsl:call-template name="state">
				<xsl:with-param name="m" select="$m"/>
			</xsl:call-template>
			<br/>
		</xsl:otherwise>
	</xsl:choose>
	<xsl:value-of select="$m/text"/>
	<xsl:if test="$m/text/@next">
		<br/>
		<xsl:call-template name="link">
			<xsl:with-param name="path"
			    select="concat('/m/', $m/@token)"/>
			<xsl:with-param name="query"
			    select="concat('t=', $m/text/@next)"/>
			<xsl:with-param name="label" select="'More'"/>
		</xsl:call-template>
	</xsl:if>
	<xsl:if test="$m/media[@kind = '3gp']">
		<br/>
		<a href="{concat(/page/@base, '/m/', $m/@token, '.3gp',
		    $sq)}">Video</a>
	</xsl:if>
	<xsl:if test="$m/@preview">
		<!-- A preview: not sent yet; Send it as shown, or Edit it. -->
		<br/>
		<xsl:value-of select="concat('Not sent yet. To ', $m/@to, '.')"/>
		<br/>
		<xsl:call-template name="submit">
			<xsl:with-param name="path"
			    select="concat('/m/', $m/@token, '/send')"/>
			<xsl:with-param name="label" select="'Send'"/>
			<xsl:with-param name="fields" select="''"/>
		</xsl:call-template>
		<br/>
		<xsl:call-template name="link">
			<xsl:with-param name="path"
			    select="concat('/m/', $m/@token, '/edit')"/>
			<xsl:with-param name="label" select="'Edit'"/>
		</xsl:call-template>
	</xsl:if>
	<xsl:for-each select="$m/delivery">
		<br/>
		<xsl:call-template name="delivery">
			<xsl:with-param name="to" select="1"/>
		</xsl:call-template>
	</xsl:for-each>
	</p>
</xsl:template>

<!-- A delivery of a message (its sender sees them): channel and state. -->
<xsl:template name="delivery">
	<xsl:param name="to" select="0"/>
	<xsl:choose>
		<xsl:when test="@channel = 'sms'">SMS</xsl:when>
		<xsl:when test="@channel = 'wappush'">WAP Push</xsl:when>
		<xsl:when test="@channel = 'mms'">MMS</xsl:when>
		<xsl:when test="@channel = 'email'">E-mail</xsl:when>
		<xsl:when test="@channel = 'link'">Link</xsl:when>
		<xsl:otherwise><xsl:value-of select="@channel"/></xsl:otherwise>
	</xsl:choose>
	<xsl:if test="$to and @address != ''">
		<xsl:value-of select="concat(' to ', @address)"/>
	</xsl:if>
	<xsl:text>: </xsl:text>
	<xsl:choose>
		<xsl:when test="@state = 'waiting' and @attempts &gt; 0">
			<xsl:value-of select="concat('Waiting, ', @attempts,
			    ' tries')"/>
		</xsl:when>
		<xsl:when test="@state = 'waiting'">Waiting</xsl:when>
		<xsl:when test="@state = 'sending'">Sending</xsl:when>
		<xsl:when test="@state = 'sent'">Sent</xsl:when>
		<xsl:when test="@state = 'delivered'">Delivered</xsl:when>
		<xsl:when test="@state = 'failed'">Failed</xsl:when>
		<xsl:otherwise><xsl:value-of select="@state"/></xsl:otherwise>
	</xsl:choose>
	<xsl:if test="@reason != ''">
		<xsl:value-of select="concat(' (', @reason, ')')"/>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'inbox' or @name = 'outbox']"
    mode="body">
	<p>
	<xsl:for-each select="list/message">
		<xsl:call-template name="link">
			<xsl:with-param name="path" select="concat('/m/', @token)"/>
			<xsl:with-param name="label" select="concat(@character,
			    ': ', @excerpt)"/>
		</xsl:call-template>
		<br/>
		<xsl:for-each select="delivery">
			<xsl:call-template name="delivery"/>
			<br/>
		</xsl:for-each>
	</xsl:for-each>
	<xsl:if test="not(list/message)">No messages.<br/></xsl:if>
	<xsl:call-template name="pager"/>
	</p>
</xsl:template>

<xsl:template match="page" mode="body"/>

</xsl:stylesheet>
